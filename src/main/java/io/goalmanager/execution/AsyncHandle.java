package io.goalmanager.execution;

import io.goalmanager.action.ActionStatus;

/** An async block started by a script: its id, its context, and its final status once done. */
final class AsyncHandle {
    final long id;
    final ActionContext context;
    private ActionStatus status;
    private boolean joined;

    AsyncHandle(long id, ActionContext context) {
        this.id = id;
        this.context = context;
    }

    synchronized void complete(ActionStatus s) {
        status = s;
        notifyAll();
    }

    /** The final status, or null while running. */
    synchronized ActionStatus status() {
        return status;
    }

    /** Waits (at most {@code millis}, or forever when negative); the final status, or null on timeout. */
    synchronized ActionStatus await(long millis) throws InterruptedException {
        if (millis < 0) {
            while (status == null) {
                wait();
            }
        } else {
            long deadline = System.currentTimeMillis() + millis;
            long left;
            while (status == null && (left = deadline - System.currentTimeMillis()) > 0) {
                wait(left);
            }
        }
        if (status != null) {
            joined = true;
        }
        return status;
    }

    synchronized boolean joined() {
        return joined;
    }
}
