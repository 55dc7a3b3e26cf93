package io.goalmanager.fol;

import java.util.ArrayList;
import java.util.List;

/**
 * Parses first-order text as scripts write it: {@code on(table,?object)},
 * {@code not(at(?object,?locA))}, {@code ~broken(x)}, nested terms, {@code ?x} / {@code !x} /
 * Prolog-style {@code X} variables, typed {@code cup:physobj}, quoted strings, numbers and
 * nullary {@code p()}.
 *
 * <p>Malformed text throws {@link FolParseException} with the column and what was expected.
 */
public final class Fol {
    /**
     * Deepest nesting of terms accepted. Far beyond any real predicate; it keeps every recursive
     * walk over terms (printing, hashing, unification, the Prolog conversion) within a thread's
     * stack whatever a client sends.
     */
    public static final int MAX_DEPTH = 1000;

    private final String text;
    private int pos;
    private int depth;

    private Fol(String text) {
        this.text = text;
    }

    /** Parses one symbol, variable or term. */
    public static Symbol parse(String text) {
        if (text == null) {
            throw new FolParseException("null", 1, "no text");
        }
        Fol p = new Fol(text);
        p.skipSpace();
        Symbol s = p.symbol(true);
        p.skipSpace();
        if (p.pos < text.length()) {
            throw p.error("unexpected '" + text.charAt(p.pos) + "' after " + s);
        }
        return s;
    }

    /** Parses a predicate; a bare name ({@code flying}) is the nullary predicate {@code flying()}. */
    public static Predicate parsePredicate(String text) {
        Symbol s = parse(text);
        if (s instanceof Term) {
            return Predicate.of((Term) s);
        }
        if (s.isVariable() || s.isNumber() || !Lexing.isPlainName(s.getName())) {
            throw new FolParseException(text, 1, "expected a predicate such as on(table,mug), got " + s);
        }
        return new Predicate(s.getName());
    }

    private FolParseException error(String what) {
        return new FolParseException(text, pos + 1, what);
    }

    private void skipSpace() {
        while (pos < text.length() && Character.isWhitespace(text.charAt(pos))) {
            pos++;
        }
    }

    private Symbol symbol(boolean top) {
        if (pos >= text.length()) {
            throw error("expected a name, variable, number or string but the text ended");
        }
        char c = text.charAt(pos);
        if (c == '~') {
            pos++;
            skipSpace();
            enter();
            Symbol inner = symbol(false);
            depth--;
            return new Predicate("not", inner);
        }
        if (c == '?' || c == '!') {
            int start = pos++;
            if (pos >= text.length() || !Lexing.isNameStart(text.charAt(pos))) {
                throw error("expected a variable name after '" + c + "'");
            }
            while (pos < text.length() && Lexing.isNamePart(text.charAt(pos))) {
                pos++;
            }
            return new Variable(text.substring(start, pos), type());
        }
        if (c == '"' || c == '\'') {
            String s = quoted(c);
            if (pos < text.length() && text.charAt(pos) == '(') {
                // a quoted functor name, as the canonical printer writes names that are not plain
                return compound(s);
            }
            return new Symbol(s, type());
        }
        if (c == '-' || c == '+' || Character.isDigit(c)) {
            return number();
        }
        if (!Lexing.isNameStart(c)) {
            throw error("expected a name, variable, number or string, found '" + c + "'");
        }
        int start = pos;
        while (pos < text.length() && Lexing.isNamePart(text.charAt(pos))) {
            pos++;
        }
        String name = text.substring(start, pos);
        int afterName = pos;
        skipSpace();
        if (pos < text.length() && text.charAt(pos) == '(') {
            return compound(name);
        }
        pos = afterName;
        String t = type();
        char first = name.charAt(0);
        if (Character.isUpperCase(first) || first == '_') {
            return new Variable(name, t);
        }
        return new Symbol(name, t);
    }

    /** The arguments of {@code name(...)}; {@code pos} is at the opening parenthesis. */
    private Predicate compound(String name) {
        enter();
        try {
            return arguments(name);
        } finally {
            depth--;
        }
    }

    private void enter() {
        if (++depth > MAX_DEPTH) {
            throw error("the predicate is nested too deeply (more than " + MAX_DEPTH + " levels)");
        }
    }

    private Predicate arguments(String name) {
        pos++;
        skipSpace();
        if (pos < text.length() && text.charAt(pos) == ')') {
            pos++;
            return new Predicate(name, List.of());
        }
        // up to two arguments (nearly every goal and fact) in locals, handed over as one List.of
        // that the predicate keeps as it is (no list grown and copied per parse)
        Symbol first = null;
        Symbol second = null;
        List<Symbol> more = null;
        int n = 0;
        while (true) {
            skipSpace();
            Symbol a = symbol(false);
            if (n == 0) {
                first = a;
            } else if (n == 1) {
                second = a;
            } else {
                if (more == null) {
                    more = new ArrayList<>();
                    more.add(first);
                    more.add(second);
                }
                more.add(a);
            }
            n++;
            skipSpace();
            if (pos >= text.length()) {
                throw error("expected ',' or ')' but the text ended");
            }
            char d = text.charAt(pos);
            if (d == ',') {
                pos++;
            } else if (d == ')') {
                pos++;
                return new Predicate(name, n == 1 ? List.of(first) : n == 2 ? List.of(first, second) : more);
            } else {
                throw error("expected ',' or ')', found '" + d + "'");
            }
        }
    }

    /** An optional {@code :type} suffix directly after a constant or variable. */
    private String type() {
        if (pos < text.length() && text.charAt(pos) == ':') {
            int save = pos;
            pos++;
            if (pos >= text.length() || !Lexing.isNameStart(text.charAt(pos))) {
                pos = save;
                throw error("expected a type name after ':'");
            }
            int start = pos;
            while (pos < text.length() && Lexing.isNamePart(text.charAt(pos))) {
                pos++;
            }
            return text.substring(start, pos);
        }
        return null;
    }

    private String quoted(char q) {
        int start = pos++;
        StringBuilder sb = new StringBuilder();
        while (pos < text.length()) {
            char c = text.charAt(pos++);
            if (c == '\\' && pos < text.length()) {
                sb.append(text.charAt(pos++));
            } else if (c == q) {
                return sb.toString();
            } else {
                sb.append(c);
            }
        }
        pos = start;
        throw error("unterminated string");
    }

    private Symbol number() {
        int start = pos;
        if (text.charAt(pos) == '-' || text.charAt(pos) == '+') {
            pos++;
        }
        while (pos < text.length() && (Character.isLetterOrDigit(text.charAt(pos)) || text.charAt(pos) == '.'
                || ((text.charAt(pos) == '-' || text.charAt(pos) == '+')
                    && (text.charAt(pos - 1) == 'e' || text.charAt(pos - 1) == 'E')))) {
            pos++;
        }
        String s = text.substring(start, pos);
        String plain = s;
        if (!Lexing.isNumber(plain) && plain.length() > 1
                && "lLfFdD".indexOf(plain.charAt(plain.length() - 1)) >= 0
                && Lexing.isNumber(plain.substring(0, plain.length() - 1))) {
            plain = plain.substring(0, plain.length() - 1);
        }
        if (!Lexing.isNumber(plain)) {
            pos = start;
            throw error("malformed number '" + s + "'");
        }
        return new Symbol(plain);
    }
}
