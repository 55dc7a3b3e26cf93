package io.goalmanager.execution;

import io.goalmanager.action.ActionStatus;
import io.goalmanager.fol.Term;

/** {@code exit(STATUS, cond)} or {@code return}: ends the current action script (or async block). */
final class ExitSignal extends RuntimeException {
    final ActionStatus status;
    final Term condition;

    ExitSignal(ActionStatus status, Term condition) {
        super(null, null, false, false);
        this.status = status;
        this.condition = condition;
    }
}
