package io.goalmanager.belief;

import alice.tuprolog.Int;
import alice.tuprolog.Struct;
import alice.tuprolog.Var;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;

import java.util.ArrayList;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;

/**
 * Converts between the project's FOL terms and tuProlog terms through tuProlog's Java API (no
 * printing and re-parsing of text).
 *
 * <ul>
 *   <li>a constant whose name is a number becomes an {@link Int}, {@link alice.tuprolog.Long} or
 *       {@link alice.tuprolog.Double}, and comes back as the same canonical text ({@code 3},
 *       {@code 3.0}, {@code -2});</li>
 *   <li>any other constant is an atom whatever its case or spaces ({@code A} stays the atom {@code 'A'});</li>
 *   <li>a nullary predicate {@code p()} is the atom {@code p}; an atom comes back as a plain
 *       {@link Symbol}, or as a nullary {@link Predicate} when it is a whole fact or clause;</li>
 *   <li>a variable becomes a {@link Var}; compound terms nest.</li>
 * </ul>
 */
final class PrologTerms {
    private PrologTerms() {
    }

    /** A ground canonical FOL term (a fact of the store) as a tuProlog term. */
    static alice.tuprolog.Term toProlog(Symbol s) {
        return toProlog(s, null);
    }

    /**
     * A FOL term as a tuProlog term; {@code vars} gives (and receives) the {@link Var} of every
     * named variable, so that its occurrences share one Var. {@code _} is a fresh Var each time.
     */
    static alice.tuprolog.Term toProlog(Symbol s, Map<Variable, Var> vars) {
        if (s.isVariable()) {
            if (Terms.isAnonymous(s)) {
                return new Var();
            }
            if (vars == null) {
                throw new IllegalArgumentException("unexpected variable " + s);
            }
            Variable key = (Variable) s.untyped();
            Var v = vars.get(key);
            if (v == null) {
                v = new Var("V" + vars.size());
                vars.put(key, v);
            }
            return v;
        }
        if (s instanceof Term) {
            Term t = (Term) s;
            if (t.size() == 0) {
                return new Struct(t.getName());
            }
            alice.tuprolog.Term[] args = new alice.tuprolog.Term[t.size()];
            for (int i = 0; i < args.length; i++) {
                args[i] = toProlog(t.get(i), vars);
            }
            // ~p is our spelling of negation as failure
            String name = t.size() == 1 && t.getName().equals("~") ? "\\+" : t.getName();
            return new Struct(name, args);
        }
        String name = s.getName();
        if (s.isNumber()) {
            return number(name);
        }
        return new Struct(name);
    }

    private static alice.tuprolog.Term number(String text) {
        if (Terms.isIntegerText(text)) {
            try {
                long v = Long.parseLong(text);
                return v == (int) v ? new Int((int) v) : new alice.tuprolog.Long(v);
            } catch (NumberFormatException tooBig) {
                return new alice.tuprolog.Double(Double.parseDouble(text));
            }
        }
        return new alice.tuprolog.Double(Double.parseDouble(text));
    }

    /** A tuProlog term in argument position as FOL: atoms are plain symbols. */
    static Symbol fromProlog(alice.tuprolog.Term t, Map<Var, Variable> vars) {
        t = t.getTerm();
        if (t instanceof Var) {
            Var v = (Var) t;
            Variable out = vars.get(v);
            if (out == null) {
                // numbered, not named after the Prolog variable: engine-made names (B_e12) mean nothing
                // outside, and numbering keeps distinct variables distinct
                out = new Variable("_G" + vars.size());
                vars.put(v, out);
            }
            return out;
        }
        if (t instanceof alice.tuprolog.Number) {
            alice.tuprolog.Number n = (alice.tuprolog.Number) t;
            return new Symbol(n.isInteger() ? Long.toString(n.longValue()) : Double.toString(n.doubleValue()));
        }
        Struct s = (Struct) t;
        if (s.getArity() == 0) {
            return new Symbol(s.getName());
        }
        return compound(s, vars);
    }

    /** A tuProlog term as a whole fact or clause: an atom is a nullary predicate. */
    static Term fromPrologTop(alice.tuprolog.Term t, Map<Var, Variable> vars) {
        t = t.getTerm();
        if (!(t instanceof Struct)) {
            throw new IllegalArgumentException("not a predicate: " + t);
        }
        Struct s = (Struct) t;
        return s.getArity() == 0 ? new Predicate(s.getName()) : compound(s, vars);
    }

    /** Converts with fresh variable names. */
    static Term fromPrologTop(alice.tuprolog.Term t) {
        return fromPrologTop(t, new IdentityHashMap<>());
    }

    private static Predicate compound(Struct s, Map<Var, Variable> vars) {
        List<Symbol> args = new ArrayList<>(s.getArity());
        for (int i = 0; i < s.getArity(); i++) {
            args.add(fromProlog(s.getArg(i), vars));
        }
        return new Predicate(s.getName(), args);
    }
}
