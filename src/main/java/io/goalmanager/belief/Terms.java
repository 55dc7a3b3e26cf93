package io.goalmanager.belief;

import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * The belief's canonical form of FOL terms. The belief ignores semantic types, treats a nullary
 * predicate {@code p()} in argument position as the atom {@code p}, and spells numbers the way
 * Prolog reads them back ({@code 007} is {@code 7}, {@code 1e3} is {@code 1000.0}), so that facts
 * that Prolog would unify are equal Java objects in the fact store.
 */
final class Terms {
    private Terms() {
    }

    /** A whole fact or query: a predicate with canonical arguments (the same object when already canonical). */
    static Term normalize(Term t) {
        List<Symbol> args = t.getArgs();
        List<Symbol> out = null;
        for (int i = 0; i < args.size(); i++) {
            Symbol a = args.get(i);
            Symbol n = normalizeArg(a);
            if (n != a && out == null) {
                out = new ArrayList<>(args.subList(0, i));
            }
            if (out != null) {
                out.add(n);
            }
        }
        if (out != null) {
            return new Predicate(t.getName(), out);
        }
        return t instanceof Predicate ? t : new Predicate(t.getName(), args);
    }

    /** An argument: untyped, numbers canonical, nullary terms as plain constants. */
    static Symbol normalizeArg(Symbol s) {
        if (s instanceof Term) {
            Term t = (Term) s;
            return t.size() == 0 ? new Symbol(t.getName()) : normalize(t);
        }
        if (s.isVariable()) {
            return s.untyped();
        }
        if (s.isNumber()) {
            String c = canonicalNumber(s.getName());
            if (!c.equals(s.getName()) || s.hasType()) {
                return new Symbol(c);
            }
            return s;
        }
        return s.untyped();
    }

    /** True when the number text has no fraction or exponent. */
    static boolean isIntegerText(String s) {
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            if (c == '.' || c == 'e' || c == 'E') {
                return false;
            }
        }
        return true;
    }

    /** The text Prolog gives back for a number: {@code Long.toString} or {@code Double.toString}. */
    static String canonicalNumber(String s) {
        if (isIntegerText(s)) {
            try {
                return Long.toString(Long.parseLong(s));
            } catch (NumberFormatException tooBig) {
                return Double.toString(Double.parseDouble(s));
            }
        }
        return Double.toString(Double.parseDouble(s));
    }

    /** An anonymous variable {@code _}: every occurrence is distinct and it is never reported. */
    static boolean isAnonymous(Symbol s) {
        return s.isVariable() && s.getName().equals("_");
    }

    /**
     * Renames the variables of a (non-ground) fact to {@code ?_0, ?_1, ...} in order of first
     * occurrence, so that two facts that differ only in variable names are equal.
     */
    static Term canonicalVariables(Term t) {
        return (Term) rename(t, new HashMap<>(), new int[1]);
    }

    private static Symbol rename(Symbol s, Map<Variable, Variable> names, int[] next) {
        if (s.isVariable()) {
            Variable v = isAnonymous(s) ? null : names.get(s);
            if (v == null) {
                v = new Variable("?_" + next[0]++);
                if (!isAnonymous(s)) {
                    names.put((Variable) s, v);
                }
            }
            return v;
        }
        if (s instanceof Term && !s.isGround()) {
            Term t = (Term) s;
            List<Symbol> out = new ArrayList<>(t.size());
            for (Symbol a : t.getArgs()) {
                out.add(rename(a, names, next));
            }
            return new Predicate(t.getName(), out);
        }
        return s;
    }

    /** The variables of a query as the caller wrote them (typed ones included), in order, without {@code _}. */
    static List<Variable> queryVariables(Term query) {
        // a list, not a set: a query has a handful of variables, and this runs on every query
        List<Variable> out = new ArrayList<>(4);
        collectNamed(query, out);
        return out;
    }

    private static void collectNamed(Symbol s, List<Variable> into) {
        if (s.isVariable()) {
            if (!isAnonymous(s) && !into.contains(s)) {
                into.add((Variable) s);
            }
        } else if (s instanceof Term && !s.isGround()) {
            List<Symbol> args = ((Term) s).getArgs();
            for (int i = 0; i < args.size(); i++) {
                collectNamed(args.get(i), into);
            }
        }
    }
}
