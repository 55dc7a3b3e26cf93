package io.goalmanager.execution;

import io.goalmanager.action.ActionStatus;
import io.goalmanager.db.ActionEntry;
import io.goalmanager.db.OperatorContext;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import org.apache.logging.log4j.Level;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;

/**
 * The scope of one running action (or async block): its variables (slots resolved when the script
 * was compiled), its actor, its caller, and the signals that stop it (cancel, suspend, timeout,
 * violated overall conditions). Statements call {@link #checkpoint()} before every step.
 */
public final class ActionContext implements OperatorContext, io.goalmanager.db.CallContext {
    final ActionInterpreter interp;
    final ActionContext parent;
    final ActionEntry entry;
    final CompiledAction code;
    final Object[] slots;
    final Symbol actor;
    final int depth;
    final ContextRecord record;
    final boolean async;

    /** Finally blocks and interrupt hooks run shielded: cancels and timeouts wait until they end. */
    int shield;
    private int seenEpoch;
    volatile boolean timedOut;
    volatile Term violatedOverall;
    OverallWatcher watcher;
    /** The async blocks this context started, oldest first; null until it starts one (under this context's monitor). */
    private volatile List<AsyncHandle> children;

    ActionContext(ActionInterpreter interp, ActionContext parent, ActionEntry entry, CompiledAction code,
                  Object[] slots, Symbol actor, ContextRecord record, boolean async) {
        this.interp = interp;
        this.parent = parent;
        this.entry = entry;
        this.code = code;
        this.slots = slots;
        this.actor = actor;
        this.depth = parent == null ? 0 : parent.depth + (async ? 0 : 1);
        this.record = record;
        this.async = async;
        this.shield = parent != null && parent.shield > 0 ? 1 : 0;
        // a signal raised after the caller last looked must not be taken as seen here
        this.seenEpoch = parent == null ? interp.epoch - 1 : parent.seenEpoch;
    }

    /** The actor of this context: {@code ?actor}. */
    @Override
    public Symbol getActor() {
        return actor;
    }

    @Override
    public io.goalmanager.state.StateMachine getState() {
        return interp.state;
    }

    @Override
    public long getGoalId() {
        return interp.goalId;
    }

    @Override
    public boolean isSimulation() {
        return interp.simulate;
    }

    /** The action this context runs, or null for a goal's root context. */
    public ActionEntry getEntry() {
        return entry;
    }

    public ActionInterpreter getInterpreter() {
        return interp;
    }

    public ContextRecord getRecord() {
        return record;
    }

    /** Records an async block this context started. */
    synchronized void addAsyncChild(AsyncHandle h) {
        if (children == null) {
            children = new ArrayList<>(2);
        }
        children.add(h);
    }

    /** The async blocks this context started so far (a copy: they may still be adding). */
    synchronized List<AsyncHandle> asyncChildren() {
        return children == null || children.isEmpty() ? List.of() : new ArrayList<>(children);
    }

    /** Whether it ever started one (read without the lock: only this context's own thread adds). */
    boolean hasAsyncChildren() {
        return children != null;
    }

    /** True when {@code other} is this context or one of its callers (async parents included). */
    boolean hasAncestorOrSelf(ActionContext other) {
        for (ActionContext c = this; c != null; c = c.parent) {
            if (c == other) {
                return true;
            }
        }
        return false;
    }

    /** The nearest enclosing action context (skipping async blocks). */
    ActionContext actionScope() {
        ActionContext c = this;
        while (c.async && c.parent != null) {
            c = c.parent;
        }
        return c;
    }

    // ------------------------------------------------------------------ signals

    /**
     * Called before every step: throws when the goal is cancelled, waits while it is suspended,
     * fails the step when an enclosing action timed out or its overall conditions stopped holding.
     */
    void checkpoint() {
        if (interp.epoch != seenEpoch || watcher != null) {
            slowCheckpoint();
        }
    }

    private void slowCheckpoint() {
        if (shield > 0) {
            return;
        }
        int epoch = interp.epoch;
        GoalThreads threads = interp.env.executor;
        if (threads.turnRequested()) {
            awaitTurn(threads, epoch);
        }
        if (interp.cancelRequested) {
            throw new CancelSignal();
        }
        if (interp.suspendRequested) {
            interp.awaitResume(this);
            if (interp.cancelRequested) {
                throw new CancelSignal();
            }
        }
        raiseFailures();
        seenEpoch = epoch;
    }

    /**
     * The checkpoint of a wait for something already under way (a primitive running on its own
     * thread): cancel, timeouts and violated overall conditions stop the wait, a suspension does not
     * (what runs finishes first, the goal stops before its next step, whose checkpoint still sees it).
     */
    private void checkpointWhileRunning() {
        if ((interp.epoch == seenEpoch && watcher == null) || shield > 0) {
            return;
        }
        if (interp.cancelRequested) {
            throw new CancelSignal();
        }
        raiseFailures();
    }

    /** Fails the step when an enclosing action timed out or its overall conditions stopped holding. */
    private void raiseFailures() {
        for (ActionContext c = this; c != null; c = c.parent) {
            if (c.timedOut) {
                throw ActionFailure.fail("timeout", new Symbol(c.entry == null ? "goal" : c.entry.getName()));
            }
            Term v = c.violatedOverall;
            if (v != null) {
                throw new ActionFailure(ActionStatus.FAIL_OVERALLCONDITIONS, v);
            }
        }
        if (watcher != null) {
            Term failed = watcher.evaluateNow();
            if (failed != null) {
                violatedOverall = failed;
                throw new ActionFailure(ActionStatus.FAIL_OVERALLCONDITIONS, failed);
            }
        }
    }

    /**
     * A compute-bound goal's turn is over: waits for the next one. A cancel or a timeout interrupts
     * the wait (the thread is registered like a blocking step); a signal that came before the thread
     * was registered skips it, and the next checkpoint asks again.
     */
    private void awaitTurn(GoalThreads threads, int epoch) {
        Thread t = Thread.currentThread();
        interp.blocked().add(t, this);
        try {
            if (interp.epoch == epoch) {
                threads.awaitTurn();
            }
        } catch (InterruptedException e) {
            if (interp.env.isClosed()) {
                throw new CancelSignal();
            }
            // the checkpoint goes on and raises the signal that interrupted the wait
        } finally {
            interp.blocked().remove(t, this);
        }
    }

    /** A blocking wait that cancels, timeouts and violated overall conditions can cut short. */
    interface Blocking<T> {
        T run() throws Exception;
    }

    /**
     * Runs a blocking operation: the thread is registered so that signals interrupt it, and the
     * pool may start a spare worker meanwhile. On an interrupt the pending signal is raised; an
     * interrupt without a signal (spurious) runs the operation again.
     */
    <T> T block(Blocking<T> op) {
        return block(op, false);
    }

    /**
     * {@link #block(Blocking)}; {@code started}: the operation is already under way (a primitive on
     * its thread), so a suspension waits for the next step instead of stopping before the wait.
     */
    <T> T block(Blocking<T> op, boolean started) {
        Thread t = Thread.currentThread();
        interp.env.executor.beginBlocking();
        interp.blocked().add(t, this);
        try {
            while (true) {
                try {
                    if (started) {
                        checkpointWhileRunning();
                    } else if (shield == 0) {
                        checkpoint();
                    }
                    return op.run();
                } catch (InterruptedException e) {
                    if (interp.env.isClosed()) {
                        throw new CancelSignal();
                    }
                    // loop: checkpoint() raises the signal that interrupted us, if any
                } catch (RuntimeException e) {
                    throw e;
                } catch (Exception e) {
                    throw ActionFailure.exception(e);
                }
            }
        } finally {
            interp.blocked().remove(t, this);
            Thread.interrupted();
            interp.env.executor.endBlocking();
        }
    }

    // ------------------------------------------------------------------ OperatorContext

    @Override
    public void sleep(long millis) {
        if (millis <= 0) {
            checkpoint();
            return;
        }
        long deadline = System.nanoTime() + millis * 1_000_000L;
        block(() -> { // block(op, false), not block(op): every frame under a sleep is kept while it sleeps
            long left;
            while ((left = deadline - System.nanoTime()) > 0) {
                Thread.sleep(left / 1_000_000L, (int) (left % 1_000_000L));
            }
            return null;
        }, false);
    }

    @Override
    public void log(String level, String message) {
        Level l = Level.getLevel(level.toUpperCase(java.util.Locale.ROOT));
        if (l == null || l == Level.OFF || l == Level.ALL || l == Level.FATAL) {
            throw new ActionFailure(ActionStatus.FAIL, new Predicate("unknownLogLevel", new Symbol(level)));
        }
        interp.logged = true;
        interp.env.scriptLog(interp.goalId, l, message);
    }

    @Override
    public ClassLoader classLoader() {
        return interp.env.classLoader;
    }

    @Override
    public Random random() {
        return interp.env.random;
    }
}
