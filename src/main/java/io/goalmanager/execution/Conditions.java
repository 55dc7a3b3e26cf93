package io.goalmanager.execution;

import io.goalmanager.asl.ast.Observability;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;

/**
 * Checks conditions in conjunctive normal form: every clause must hold, a clause holds when one of
 * its predicates holds (observed first when an observer exists, else inferred, unless flagged).
 * The first solution of a predicate binds its free variables ({@code docs/semantics.md#conditions}).
 */
final class Conditions {
    private Conditions() {
    }

    /**
     * Null when every clause holds; otherwise the fail condition: {@code not(p)} for one failed
     * predicate, {@code not(or(p,q))} for a failed disjunction, {@code and(...)} of several.
     */
    static Term check(ActionContext ctx, CompiledAction.Clause[] clauses, boolean bind) {
        if (clauses.length == 0) {
            return null;
        }
        List<Term> failed = null;
        for (CompiledAction.Clause c : clauses) {
            Predicate[] tried = null; // what failed, made only when an atom does
            boolean ok = false;
            for (int i = 0; i < c.atoms.length; i++) {
                CompiledAction.Atom a = c.atoms[i];
                Predicate p = a.template.bind(ctx.slots);
                List<Map<Variable, Symbol>> sol = ctx.interp.holds(ctx, p, a.mode);
                if (!sol.isEmpty()) {
                    if (bind) {
                        a.template.bindBack(ctx.slots, ctx.code.slotTypes, sol.get(0));
                    }
                    ok = true;
                    break;
                }
                if (tried == null) {
                    tried = new Predicate[c.atoms.length];
                }
                tried[i] = p;
            }
            if (!ok) {
                if (failed == null) {
                    failed = new ArrayList<>(1);
                }
                if (tried == null) {
                    tried = new Predicate[0]; // a clause of no atoms
                }
                failed.add(tried.length == 1 ? negate(tried[0]) : new Predicate("not", new Predicate("or", tried)));
            }
        }
        if (failed == null) {
            return null;
        }
        return failed.size() == 1 ? failed.get(0) : new Predicate("and", failed);
    }

    /** Like {@link #check} from another thread: belief only (observed predicates are taken as holding), no bindings. */
    static Term checkReadOnly(ActionContext ctx, CompiledAction.Clause[] clauses) {
        for (CompiledAction.Clause c : clauses) {
            boolean ok = false;
            Predicate first = null;
            for (CompiledAction.Atom a : c.atoms) {
                if (a.mode == Observability.OBSERVE) {
                    ok = true;
                    break;
                }
                Predicate p = a.template.bind(ctx.slots);
                if (a.mode == Observability.DEFAULT && ctx.interp.env.db.getObservers().canObserve(p)) {
                    ok = true;
                    break;
                }
                if (ctx.interp.state.holds(p)) {
                    ok = true;
                    break;
                }
                if (first == null) {
                    first = p;
                }
            }
            if (!ok) {
                return negate(first);
            }
        }
        return null;
    }

    /** {@code not(p)}, or {@code q} for {@code p = not(q)}. */
    static Term negate(Predicate p) {
        if (p.isNegation() && p.get(0) instanceof Term) {
            return (Term) p.get(0);
        }
        return new Predicate("not", p);
    }
}
