package io.goalmanager.remote;

import io.goalmanager.db.PrimitiveInvoker;
import io.goalmanager.remote.proto.CallResult;

import java.util.concurrent.CompletableFuture;

/**
 * One Invoke waiting for its CallResult. Cancelling it (the goal was cancelled, the action timed
 * out, its overall conditions stopped holding) tells the component to stop the call.
 */
final class RemoteCall extends CompletableFuture<Object> implements PrimitiveInvoker.Call {
    private final ComponentSession session;
    private final long id;
    private final String action;
    private final boolean observer;
    private final boolean suspendable;

    RemoteCall(ComponentSession session, long id, String action, boolean observer, boolean suspendable) {
        this.session = session;
        this.id = id;
        this.action = action;
        this.observer = observer;
        this.suspendable = suspendable;
    }

    long id() {
        return id;
    }

    /** Ends the call with the component's answer. */
    void finish(CallResult r) {
        try {
            complete(CallOutcomes.value(r, observer, action));
        } catch (RuntimeException e) {
            completeExceptionally(e);
        }
    }

    @Override
    public boolean cancel(boolean mayInterruptIfRunning) {
        boolean cancelled = super.cancel(mayInterruptIfRunning);
        if (cancelled) {
            session.cancelled(this);
        }
        return cancelled;
    }

    @Override
    public boolean isSuspendable() {
        return suspendable;
    }

    @Override
    public void suspend() {
        if (!isDone()) {
            session.pause(this, true);
        }
    }

    @Override
    public void resume() {
        if (!isDone()) {
            session.pause(this, false);
        }
    }
}
