package io.goalmanager.fol;

import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * Syntactic unification of symbols with a substitution map. Semantic types are compatible when one
 * side has none or both are equal; the belief ignores types altogether.
 */
public final class Unifier {
    private Unifier() {
    }

    /** The most general unifier of {@code a} and {@code b}, or {@code null} when they do not unify. */
    public static Map<Variable, Symbol> unify(Symbol a, Symbol b) {
        Map<Variable, Symbol> bindings = new HashMap<>();
        return unify(a, b, bindings) ? bindings : null;
    }

    /** Unifies {@code a} and {@code b}, extending {@code bindings}; false (bindings then undefined) when they clash. */
    public static boolean unify(Symbol a, Symbol b, Map<Variable, Symbol> bindings) {
        a = walk(a, bindings);
        b = walk(b, bindings);
        if (a.equals(b)) {
            return true;
        }
        if (a.isVariable()) {
            return bind((Variable) a, b, bindings);
        }
        if (b.isVariable()) {
            return bind((Variable) b, a, bindings);
        }
        if (a instanceof Term && b instanceof Term) {
            Term ta = (Term) a;
            Term tb = (Term) b;
            if (!ta.getName().equals(tb.getName()) || ta.size() != tb.size()) {
                return false;
            }
            List<Symbol> xa = ta.getArgs();
            List<Symbol> xb = tb.getArgs();
            for (int i = 0; i < xa.size(); i++) {
                if (!unify(xa.get(i), xb.get(i), bindings)) {
                    return false;
                }
            }
            return true;
        }
        if (a instanceof Term || b instanceof Term) {
            return false;
        }
        return a.getName().equals(b.getName())
                && (a.getType() == null || b.getType() == null || a.getType().equals(b.getType()));
    }

    private static Symbol walk(Symbol s, Map<Variable, Symbol> bindings) {
        while (s.isVariable()) {
            Symbol v = bindings.get(s);
            if (v == null) {
                return s;
            }
            s = v;
        }
        return s;
    }

    private static boolean bind(Variable v, Symbol value, Map<Variable, Symbol> bindings) {
        // a typed variable takes only constants of its type (or untyped ones), as constants do
        if (v.getType() != null && !value.isVariable() && !(value instanceof Term) && value.getType() != null
                && !v.getType().equals(value.getType())) {
            return false;
        }
        if (occurs(v, value, bindings)) {
            return false;
        }
        bindings.put(v, value);
        return true;
    }

    private static boolean occurs(Variable v, Symbol s, Map<Variable, Symbol> bindings) {
        s = walk(s, bindings);
        if (s.equals(v)) {
            return true;
        }
        if (s instanceof Term && !s.isGround()) {
            for (Symbol a : ((Term) s).getArgs()) {
                if (occurs(v, a, bindings)) {
                    return true;
                }
            }
        }
        return false;
    }

    /** Applies {@code bindings} fully (following chains of variables) to {@code s}. */
    public static Symbol resolve(Symbol s, Map<Variable, Symbol> bindings) {
        if (s.isVariable()) {
            Symbol v = walk(s, bindings);
            return v.isVariable() ? v : resolve(v, bindings);
        }
        if (s instanceof Term && !s.isGround()) {
            Term t = (Term) s;
            Symbol[] out = new Symbol[t.size()];
            for (int i = 0; i < out.length; i++) {
                out[i] = resolve(t.get(i), bindings);
            }
            return t.withArgs(java.util.Arrays.asList(out));
        }
        return s;
    }

    /**
     * True when {@code specific} is an instance of {@code general}: some substitution of the
     * variables of {@code general} (only) makes them equal. {@code on(table,mug)} is an instance of
     * {@code on(table,?x)}; the converse is false.
     */
    public static boolean isInstanceOf(Symbol specific, Symbol general) {
        return match(general, specific, new HashMap<>());
    }

    /** One-way matching: binds variables of {@code pattern} only. */
    public static boolean match(Symbol pattern, Symbol value, Map<Variable, Symbol> bindings) {
        if (pattern.isVariable()) {
            Symbol bound = bindings.get(pattern);
            if (bound == null) {
                bindings.put((Variable) pattern, value);
                return true;
            }
            return bound.equals(value);
        }
        if (pattern instanceof Term) {
            if (!(value instanceof Term)) {
                return false;
            }
            Term p = (Term) pattern;
            Term v = (Term) value;
            if (!p.getName().equals(v.getName()) || p.size() != v.size()) {
                return false;
            }
            for (int i = 0; i < p.size(); i++) {
                if (!match(p.get(i), v.get(i), bindings)) {
                    return false;
                }
            }
            return true;
        }
        if (value.isVariable() || value instanceof Term) {
            return false;
        }
        return pattern.getName().equals(value.getName())
                && (pattern.getType() == null || value.getType() == null || pattern.getType().equals(value.getType()));
    }
}
