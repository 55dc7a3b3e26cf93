package io.goalmanager.fol;

import java.util.ArrayList;
import java.util.List;

/**
 * Builds FOL values from text or parts, with the static methods DIARC scripts call on DIARC's
 * {@code edu.tufts.hrilab.fol.Factory} ({@code op:invokeStaticMethod("edu.tufts.hrilab.fol.Factory",
 * "createPredicate", "text(Y)")} reaches this class) and as the operators {@code op:createPredicate},
 * {@code op:createSymbol}, ... of the same names.
 *
 * <p>Text is read as everywhere else in the Goal Manager: {@code on(cup,table)}, a capitalised
 * name or {@code ?x} / {@code !x} is a variable, {@code cup:physobj} is typed, quotes keep a name
 * as written. Text that is not FOL fails with {@link IllegalArgumentException}, so the script step
 * fails with the reason instead of carrying on with a null.
 */
public final class Factory {
    private Factory() {
    }

    /**
     * A symbol, variable or predicate, whichever the text is: {@code on(a,b)} a predicate, {@code X}
     * or {@code ?x} a variable, anything else a constant (quoted text: the text between the quotes).
     * Null or empty text gives null.
     */
    public static Symbol createFOL(String text) {
        if (text == null || text.isEmpty()) {
            return null;
        }
        String t = text.trim();
        if (t.length() >= 2 && t.startsWith("\"") && t.endsWith("\"")) {
            return createSymbol(t);
        }
        if (t.indexOf('(') < 0 && t.indexOf(',') < 0) {
            if (isVariableName(t)) {
                return createVariable(t);
            }
            return createSymbol(t);
        }
        return createPredicate(t);
    }

    /**
     * A constant from {@code name} or {@code name:type}; quoted text keeps everything between the
     * quotes (colons too) as the name. Null or empty text gives null.
     */
    public static Symbol createSymbol(String text) {
        if (text == null || text.isEmpty()) {
            return null;
        }
        String t = text.trim();
        if (t.length() >= 2 && t.charAt(0) == '"' && t.lastIndexOf('"') > 0) {
            int close = t.lastIndexOf('"');
            String rest = t.substring(close + 1);
            if (rest.isEmpty()) {
                return new Symbol(t.substring(1, close));
            }
            if (rest.length() > 1 && rest.charAt(0) == ':') {
                return new Symbol(t.substring(1, close), rest.substring(1));
            }
            return new Symbol(t); // not one quoted name: the text as it is
        }
        int colon = t.indexOf(':');
        if (colon > 0 && colon < t.length() - 1 && t.indexOf(':', colon + 1) < 0) {
            return new Symbol(t.substring(0, colon), t.substring(colon + 1));
        }
        return new Symbol(t); // no type, or colons that do not separate one (12:30:05): all name
    }

    /** A constant with this name and semantic type (null or empty: none). */
    public static Symbol createSymbol(String name, String type) {
        return new Symbol(name, type);
    }

    /** A variable from {@code X}, {@code ?x}, {@code !x}, optionally {@code :type}. */
    public static Variable createVariable(String text) {
        if (text == null || text.isEmpty()) {
            return null;
        }
        String t = text.trim();
        String type = null;
        int colon = t.indexOf(':');
        if (colon > 0) {
            type = t.substring(colon + 1);
            t = t.substring(0, colon);
        }
        return createVariable(t, type);
    }

    /** A variable with this name ({@code X}, {@code ?x}, {@code !x}) and semantic type (null: none). */
    public static Variable createVariable(String name, String type) {
        if (name == null || name.isEmpty()) {
            return null;
        }
        if (!isVariableName(name) || name.indexOf(' ') >= 0 || name.indexOf(',') >= 0 || name.indexOf(')') >= 0) {
            throw new IllegalArgumentException("'" + name + "' is not a variable name (X, ?x or !x)");
        }
        return new Variable(name, type == null || type.isEmpty() ? null : type);
    }

    /**
     * A predicate from text: {@code at(robot,kitchen)}, {@code not(on(X,table))}; a bare name is
     * the nullary predicate of that name.
     */
    public static Predicate createPredicate(String text) {
        if (text == null || text.isBlank()) {
            throw new IllegalArgumentException("no text for a predicate");
        }
        String t = text.trim();
        if (t.indexOf('(') < 0 && t.indexOf(')') < 0) {
            return new Predicate(t); // a name, possibly with characters the parser would not take
        }
        try {
            return Fol.parsePredicate(t);
        } catch (FolParseException e) {
            throw new IllegalArgumentException("'" + text + "' is not a predicate: " + e.getMessage(), e);
        }
    }

    /** A predicate whose arguments are read from text, each as {@link #createFOL} reads it. */
    public static Predicate createPredicate(String name, String... args) {
        List<Symbol> out = new ArrayList<>(args.length);
        for (String a : args) {
            Symbol s = createFOL(a);
            if (s == null) {
                throw new IllegalArgumentException("empty argument of " + name);
            }
            out.add(s);
        }
        return new Predicate(name, out);
    }

    /** A predicate with these arguments. */
    public static Predicate createPredicate(String name, Symbol... args) {
        return new Predicate(name, args);
    }

    /** A predicate with these arguments. */
    public static Predicate createPredicate(String name, List<? extends Symbol> args) {
        return new Predicate(name, args);
    }

    /** {@code not(name(args))}. */
    public static Predicate createNegatedPredicate(String name, Symbol... args) {
        return createNegatedPredicate(new Predicate(name, args));
    }

    /** {@code not(name(args))}. */
    public static Predicate createNegatedPredicate(String name, List<? extends Symbol> args) {
        return createNegatedPredicate(new Predicate(name, args));
    }

    /** The negation of {@code p}: {@code not(p)}, or q when p is {@code not(q)}. */
    public static Predicate createNegatedPredicate(Predicate p) {
        if (p.isNegation() && p.get(0) instanceof Term) {
            return Predicate.of((Term) p.get(0));
        }
        return new Predicate("not", p);
    }

    private static boolean isVariableName(String t) {
        char c = t.charAt(0);
        return c == '?' || c == '!' || Character.isUpperCase(c) || c == '_';
    }
}
