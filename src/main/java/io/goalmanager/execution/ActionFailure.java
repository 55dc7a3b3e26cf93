package io.goalmanager.execution;

import io.goalmanager.action.ActionStatus;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;

/**
 * A failed step: its status travels unchanged up through the calling steps and enclosing blocks
 * until a {@code catch} takes it or it reaches the goal. Carries the fail condition
 * ({@code not(p)}, {@code exception(Class,"msg")}, {@code not(found(name))}, ...).
 *
 * <p>Thrown often in normal control flow, so it records no stack trace.
 */
public final class ActionFailure extends RuntimeException {
    private final ActionStatus status;
    private final Term condition;

    public ActionFailure(ActionStatus status, Term condition) {
        super(status + (condition == null ? "" : " " + condition), null, false, false);
        this.status = status;
        this.condition = condition;
    }

    public ActionStatus getStatus() {
        return status;
    }

    /** The fail condition, or null when none is known. */
    public Term getCondition() {
        return condition;
    }

    static ActionFailure notFound(String name) {
        return new ActionFailure(ActionStatus.FAIL_NOTFOUND, new Predicate("not", new Predicate("found", new Symbol(name))));
    }

    static ActionFailure exception(Throwable t) {
        String msg = t.getMessage() == null ? "" : t.getMessage();
        return new ActionFailure(ActionStatus.FAIL,
                new Predicate("exception", new Symbol(t.getClass().getName()), new Symbol(msg)));
    }

    static ActionFailure fail(String reason, Symbol... args) {
        return new ActionFailure(ActionStatus.FAIL, new Predicate(reason, args));
    }
}
