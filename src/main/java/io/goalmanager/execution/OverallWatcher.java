package io.goalmanager.execution;

import io.goalmanager.fol.Term;
import io.goalmanager.state.StateChange;
import io.goalmanager.state.StateListener;

/**
 * Keeps checking an action's overall conditions while it runs: before each step of its body
 * ({@link #evaluateNow()}) and on every change of the belief (as a state listener), in which case
 * a violation interrupts whatever the action is blocked in (a sleep, a primitive, a join).
 */
final class OverallWatcher implements StateListener {
    private final ActionContext ctx;
    private final CompiledAction.Clause[] clauses;

    OverallWatcher(ActionContext ctx, CompiledAction.Clause[] clauses) {
        this.ctx = ctx;
        this.clauses = clauses;
    }

    /** The fail condition when an overall condition does not hold now, else null. */
    Term evaluateNow() {
        return Conditions.check(ctx, clauses, false);
    }

    @Override
    public void stateChanged(StateChange change) {
        if (ctx.violatedOverall != null) {
            return;
        }
        Term failed;
        try {
            // from another thread: inferred conditions only, no observers, no bindings written
            failed = Conditions.checkReadOnly(ctx, clauses);
        } catch (RuntimeException e) {
            return; // the next step's check reports it
        }
        if (failed != null) {
            ctx.violatedOverall = failed;
            ctx.interp.signal(ctx);
        }
    }
}
