package io.goalmanager.asl;

import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;

import java.util.List;
import java.util.regex.Pattern;

/**
 * How the writer spells the smallest pieces of ASL: literals, predicates and the symbols inside
 * them, string literals, variables and names. Each checks that what it writes reads back as the
 * same value and throws {@link IllegalArgumentException} when it would not.
 */
final class LiteralWriter {
    private static final Pattern NAME = Pattern.compile("[a-zA-Z_$][a-zA-Z0-9_$]*");
    private static final Pattern NUMBER =
            Pattern.compile("-?([0-9]+(\\.[0-9]+)?|\\.[0-9]+)([eE][+-]?[0-9]+)?");
    static final Pattern VARIABLE = Pattern.compile("[?!][a-zA-Z_$][a-zA-Z0-9_$]*");

    private LiteralWriter() {
    }

    static String literal(Object v) {
        if (v instanceof Boolean) {
            return v.toString();
        }
        if (v instanceof Integer) {
            return v.toString();
        }
        if (v instanceof Long) {
            return v + "l"; // without the suffix a small number would read back as an Integer
        }
        if (v instanceof Float) {
            float f = (Float) v;
            if (Float.isNaN(f) || Float.isInfinite(f)) {
                throw new IllegalArgumentException("ASL has no literal for " + f);
            }
            return Float.toString(f) + "f";
        }
        if (v instanceof Double) {
            return doubleText((Double) v);
        }
        if (v instanceof Symbol && !(v instanceof Variable) && !(v instanceof Term)) {
            Symbol s = (Symbol) v;
            if (s.hasType()) {
                return ident(s.getName(), "typed constant") + ":" + ident(s.getType(), "semantic type");
            }
            if (isQualifiedName(s.getName())) {
                return s.getName();
            }
            throw new IllegalArgumentException("the symbol '" + s.getName() + "' is not a name ASL can write bare");
        }
        throw new IllegalArgumentException("ASL has no literal for " + v + " (" + (v == null ? "null" : v.getClass().getName()) + ")");
    }

    static String doubleText(double d) {
        if (Double.isNaN(d) || Double.isInfinite(d)) {
            throw new IllegalArgumentException("ASL has no literal for " + d);
        }
        return Double.toString(d); // always holds a '.' or an exponent, so it reads back as a Double
    }

    /** A predicate value in an argument position: {@code goal(mostRecent)}; {@code not(p)} stays as written. */
    static String termValue(Term t) {
        StringBuilder sb = new StringBuilder();
        term(t, sb);
        return sb.toString();
    }

    /** A predicate of a condition, effect or observes declaration. */
    static String predicate(Symbol p) {
        if (!(p instanceof Term)) {
            return ident(p.getName(), "predicate name") + "()";
        }
        return termValue((Term) p);
    }

    private static void term(Term t, StringBuilder sb) {
        sb.append(ident(t.getName(), "predicate name")).append('(');
        List<Symbol> args = t.getArgs();
        for (int i = 0; i < args.size(); i++) {
            if (i > 0) {
                sb.append(',');
            }
            symbol(args.get(i), sb);
        }
        sb.append(')');
    }

    /**
     * A symbol inside a predicate. The loader reads a bare capitalised name as a Prolog variable, a
     * number through its Java type, and a string as a constant with exactly that name, so a
     * constant that would not read back as itself is quoted.
     */
    static void symbol(Symbol s, StringBuilder sb) {
        if (s instanceof Term) {
            term((Term) s, sb);
            return;
        }
        String name = s.getName();
        if (s.isVariable()) {
            if (VARIABLE.matcher(name).matches()) {
                sb.append(name);
                if (s.hasType()) {
                    sb.append(':').append(ident(s.getType(), "semantic type"));
                }
                return;
            }
            if (!s.hasType() && isPrologVariable(name)) {
                sb.append(name);
                return;
            }
            throw new IllegalArgumentException("the variable '" + s + "' cannot be written in ASL");
        }
        if (s.hasType()) {
            sb.append(ident(name, "typed constant")).append(':').append(ident(s.getType(), "semantic type"));
            return;
        }
        if (isQualifiedName(name) && !isPrologVariable(name) || name.equals("true") || name.equals("false")) {
            sb.append(name); // inside a predicate a bare true/false is the constant of that name
        } else if (NUMBER.matcher(name).matches() && name.equals(numberSymbolName(name))) {
            sb.append(name);
        } else {
            sb.append(AslStrings.quote(name));
        }
    }

    /** A bare name the loader turns into a Prolog variable inside a predicate. */
    private static boolean isPrologVariable(String name) {
        return isIdent(name) && (Character.isUpperCase(name.charAt(0)) || name.charAt(0) == '_');
    }

    /** The symbol name the loader gives the number {@code text}: its Java value printed. */
    private static String numberSymbolName(String text) {
        try {
            if (text.contains(".") || text.contains("e") || text.contains("E")) {
                return Double.toString(Double.parseDouble(text));
            }
            long l = Long.parseLong(text);
            return Long.toString(l);
        } catch (NumberFormatException e) {
            return null;
        }
    }

    /** A string literal whose content between the quotes is {@code raw}, escapes kept as written. */
    static String textLiteral(String raw) {
        StringBuilder sb = new StringBuilder(raw.length() + 2).append('"');
        for (int i = 0; i < raw.length(); i++) {
            char c = raw.charAt(i);
            if (c == '\\') {
                if (i + 1 < raw.length()) {
                    sb.append(c).append(raw.charAt(++i)); // an escape pair stays as it was
                } else {
                    sb.append("\\\\"); // a lone trailing backslash would swallow the closing quote
                }
            } else if (c == '"') {
                sb.append("\\\"");
            } else {
                sb.append(c);
            }
        }
        return sb.append('"').toString();
    }

    static String variable(String name, String what) {
        if (name == null || !VARIABLE.matcher(name).matches()) {
            throw new IllegalArgumentException("the " + what + " '" + name + "' is not a ?variable or !variable");
        }
        return name;
    }

    static String ident(String name, String what) {
        if (name == null || !isIdent(name)) {
            throw new IllegalArgumentException("the " + what + " '" + name + "' is not an identifier");
        }
        return name;
    }

    /** A NAME token or keyword, which the grammar accepts wherever a name is expected. */
    static boolean isIdent(String s) {
        return NAME.matcher(s).matches() && !s.equals("true") && !s.equals("false");
    }

    static boolean isQualifiedName(String s) {
        if (s.isEmpty()) {
            return false;
        }
        for (String part : s.split("\\.", -1)) {
            if (!isIdent(part)) {
                return false;
            }
        }
        return true;
    }
}
