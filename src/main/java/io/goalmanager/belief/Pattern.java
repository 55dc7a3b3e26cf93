package io.goalmanager.belief;

import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;

import java.util.ArrayList;
import java.util.List;

/**
 * A canonical query or retract pattern compiled for matching against ground facts: its distinct
 * variables get slot numbers, and a match fills an array of values instead of building a map
 * (the fact store's inner loop).
 */
final class Pattern {
    private final Term term;
    private final Variable[] slots;

    /** @param canonical a term in the belief's canonical form ({@link Terms#normalize}) */
    Pattern(Term canonical) {
        this.term = canonical;
        List<Variable> vars = new ArrayList<>();
        collect(canonical, vars);
        this.slots = vars.toArray(new Variable[0]);
    }

    private static void collect(Symbol s, List<Variable> into) {
        if (s.isVariable()) {
            if (!Terms.isAnonymous(s) && !into.contains(s)) {
                into.add((Variable) s);
            }
        } else if (s instanceof Term && !s.isGround()) {
            for (Symbol a : ((Term) s).getArgs()) {
                collect(a, into);
            }
        }
    }

    Term term() {
        return term;
    }

    Functor functor() {
        return Functor.of(term);
    }

    int slotCount() {
        return slots.length;
    }

    /** The slot of a canonical (untyped) variable, -1 when it does not occur. */
    int slotOf(Variable v) {
        for (int i = 0; i < slots.length; i++) {
            if (slots[i].equals(v)) {
                return i;
            }
        }
        return -1;
    }

    /** Matches a ground fact of the same functor; on success {@code values} holds the bindings by slot. */
    boolean match(Term fact, Symbol[] values) {
        if (values.length > 0) {
            java.util.Arrays.fill(values, null);
        }
        List<Symbol> p = term.getArgs();
        List<Symbol> f = fact.getArgs();
        for (int i = 0; i < p.size(); i++) {
            if (!match(p.get(i), f.get(i), values)) {
                return false;
            }
        }
        return true;
    }

    private boolean match(Symbol p, Symbol v, Symbol[] values) {
        if (p.isVariable()) {
            if (Terms.isAnonymous(p)) {
                return true;
            }
            int i = slotOf((Variable) p);
            if (values[i] == null) {
                values[i] = v;
                return true;
            }
            return values[i].equals(v);
        }
        if (p.isGround()) {
            return p.equals(v);
        }
        // a compound pattern with variables inside
        if (!(v instanceof Term)) {
            return false;
        }
        Term pt = (Term) p;
        Term vt = (Term) v;
        if (pt.size() != vt.size() || !pt.getName().equals(vt.getName())) {
            return false;
        }
        for (int i = 0; i < pt.size(); i++) {
            if (!match(pt.get(i), vt.get(i), values)) {
                return false;
            }
        }
        return true;
    }
}
