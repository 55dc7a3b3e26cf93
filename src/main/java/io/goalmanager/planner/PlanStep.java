package io.goalmanager.planner;

import io.goalmanager.db.ActionEntry;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;

import java.util.List;

/**
 * One step of a plan: a bound action call, with what the planner assumed about it.
 *
 * @param entry the action
 * @param actor its {@code ?actor}
 * @param args  the values of its input roles, in order
 * @param pre   the condition literals the planner relied on (bound; untyped)
 * @param add   facts it makes hold
 * @param del   facts it makes false; a variable left in one stands for any value (the step
 *              retracts every match)
 */
public record PlanStep(ActionEntry entry, Symbol actor, List<Symbol> args, List<Predicate> pre, List<Predicate> add,
                       List<Predicate> del) {
    public PlanStep {
        args = List.copyOf(args);
        pre = List.copyOf(pre);
        add = List.copyOf(add);
        del = List.copyOf(del);
    }

    /** The values to call the action with. */
    public Object[] argValues() {
        return args.toArray();
    }

    /** The call as the context tree shows it: {@code stack(self,a,b)}. */
    public String text() {
        StringBuilder sb = new StringBuilder(entry.getName()).append('(').append(actor);
        for (Symbol a : args) {
            sb.append(',').append(a);
        }
        return sb.append(')').toString();
    }

    @Override
    public String toString() {
        return text();
    }
}
