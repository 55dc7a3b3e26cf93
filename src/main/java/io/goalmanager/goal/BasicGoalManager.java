package io.goalmanager.goal;

import io.goalmanager.action.ActionStatus;
import io.goalmanager.execution.ActionFailure;
import io.goalmanager.execution.ActionInterpreter;
import io.goalmanager.execution.CancelSignal;
import io.goalmanager.execution.ExecutionEnvironment;
import io.goalmanager.execution.GoalThreads;
import io.goalmanager.execution.VmErrors;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.state.StateMachine;
import org.apache.logging.log4j.LogManager;
import org.apache.logging.log4j.Logger;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.Executor;
import java.util.concurrent.RejectedExecutionException;
import java.util.concurrent.atomic.AtomicLong;

/**
 * Goal submission and tracking ({@code docs/semantics.md#statuses}, {@code #goal-control}): each goal gets an {@link ActionInterpreter}
 * running on the environment's goal threads, concurrently with the others. A SIMULATE goal runs
 * on a copy of the state machine. Cancel, suspend and resume work on pending and active goals.
 */
public final class BasicGoalManager implements AutoCloseable {
    private static final Logger LOG = LogManager.getLogger(BasicGoalManager.class);

    private final ExecutionEnvironment env;
    private final GoalResolver resolver;
    /** The agent's name as a symbol: the actor of goals that name none. */
    private final Symbol agent;
    private final AtomicLong ids = new AtomicLong();
    private final GoalTable goals = new GoalTable();
    private final List<GoalListener> listeners = new CopyOnWriteArrayList<>();
    /** Ended goals kept by default; older ones are forgotten (their ids then answer UNKNOWN). */
    public static final int DEFAULT_RETENTION = 100_000;
    private volatile int retention = DEFAULT_RETENTION;
    /**
     * Ended SIMULATE goals that keep their simulated state by default; older ones release it. Much
     * fewer than the ended goals kept: a copy pins every page of the real belief rewritten since
     * the copy was made, up to the whole belief per kept copy.
     */
    public static final int DEFAULT_SIMULATED_STATE_RETENTION = 1_000;
    private volatile int simulatedStateRetention = DEFAULT_SIMULATED_STATE_RETENTION;
    /** The ended SIMULATE goals that still keep their simulated state, oldest first (guarded by itself). */
    private final ArrayDeque<Goal> keptStates = new ArrayDeque<>();
    private volatile boolean closed;

    public BasicGoalManager(ExecutionEnvironment env, GoalResolver resolver) {
        this.env = env;
        this.resolver = resolver;
        this.agent = new Symbol(env.getAgentName());
        env.setGoalSolver(resolver);
    }

    public GoalResolver getResolver() {
        return resolver;
    }

    /**
     * Submits a goal; it starts as soon as a goal thread is free. The actor is the goal's own when
     * it names one ({@code goal(robot1,at(robot1,kitchen))}, or an action signature's first
     * argument), else the agent name.
     */
    public long submit(Predicate goal, ExecutionType type) {
        return submit(goal, type, null);
    }

    /**
     * Submits a goal as {@link #submit(Predicate, ExecutionType)} does; when {@code wakeUp} is not
     * null the goal thread's wake-up for it may be left to {@code wakeUp} (see
     * {@link GoalThreads#execute(Runnable, Executor)}).
     */
    public long submit(Predicate goal, ExecutionType type, Executor wakeUp) {
        return start(goal, type, type == ExecutionType.SIMULATE ? env.getState().copy() : env.getState(), wakeUp);
    }

    /**
     * Submits a SIMULATE goal that acts on {@code simulation} itself, the state of a simulated goal,
     * not on a new copy of the real state: a goal that a simulation submits ({@code act:submitGoal})
     * starts from what the simulation did so far, and the simulation, once it has joined the goal,
     * sees what the goal did, as an acting goal sees what the goals it submits do to the real state.
     */
    public long submitWithin(Predicate goal, StateMachine simulation) {
        return start(goal, ExecutionType.SIMULATE, Objects.requireNonNull(simulation, "simulation"), null);
    }

    private long start(Predicate goal, ExecutionType type, StateMachine state, Executor wakeUp) {
        if (closed) {
            throw new IllegalStateException("the goal manager is closed");
        }
        long id = ids.incrementAndGet();
        GoalResolver.Signature sig = signatureOrNull(goal);
        Symbol actor = sig != null ? sig.actor() : actorOf(goal);
        ActionInterpreter interp = new ActionInterpreter(env, id, goal, state, type == ExecutionType.SIMULATE, actor);
        Goal g = new Goal(id, goal, actor, type, interp);
        GoalTask task = new GoalTask(g, sig);
        interp.setSuspendListener(task);
        goals.put(g);
        transition(g, () -> true); // PENDING
        try {
            if (wakeUp == null) {
                env.getExecutor().execute(task);
            } else {
                env.getExecutor().execute(task, wakeUp);
            }
        } catch (RejectedExecutionException e) {
            finish(g, GoalStatus.CANCELED, ActionStatus.CANCEL, null);
        } catch (VirtualMachineError e) {
            failFatally(g, e); // no memory even to queue it
        }
        return id;
    }

    /**
     * A goal as a task of the goal threads, which may ask it to take turns while it computes; also
     * what hears of its suspension (one object per goal for both).
     */
    private final class GoalTask implements GoalThreads.Preemptible, ActionInterpreter.SuspendListener {
        private final Goal goal;
        private final GoalResolver.Signature sig;

        GoalTask(Goal goal, GoalResolver.Signature sig) {
            this.goal = goal;
            this.sig = sig;
        }

        @Override
        public void run() {
            BasicGoalManager.this.run(goal, sig);
        }

        @Override
        public void requestSafePoint() {
            goal.interpreter().requestCheckpoint();
        }

        @Override
        public void suspended() {
            transition(goal, goal::markSuspended);
        }

        @Override
        public void resumed() {
            transition(goal, goal::markResumed);
        }
    }

    /** The action call a goal stands for, or null for a state goal. */
    private GoalResolver.Signature signatureOrNull(Predicate goal) {
        if (GoalResolver.stateOf(goal) != null) {
            return null;
        }
        return resolver.signatureOf(goal, agent);
    }

    /** The actor a {@code goal(actor,state)} names, else the agent name. */
    private Symbol actorOf(Predicate goal) {
        if (GoalResolver.stateOf(goal) != null && !goal.get(0).isVariable() && !(goal.get(0) instanceof Term)) {
            return goal.get(0);
        }
        return agent;
    }

    private void run(Goal g, GoalResolver.Signature sig) {
        // the goal id reaches log lines through ThreadContext: set by the first line a goal logs
        // (putting it for every goal would copy log4j's context map twice per goal)
        try {
            synchronized (g.events) {
                boolean changed = g.start();
                if (!g.wasStarted() || g.getStatus().isTerminated()) {
                    return; // cancelled while pending
                }
                if (changed) {
                    publish(g);
                }
            }
            ActionInterpreter interp = g.interpreter();
            if (interp.isCancelRequested()) {
                throw new CancelSignal();
            }
            if (sig != null && env.getActionDatabase().getVersion() == sig.version()) {
                interp.runAction(interp.getRootContext(), sig.entry(), sig.args(), sig.actor());
            } else {
                resolver.achieve(interp.getRootContext(), g.getPredicate(), g.getActor());
            }
            end(g, GoalStatus.SUCCEEDED, ActionStatus.SUCCESS, null);
        } catch (ActionFailure f) {
            end(g, GoalStatus.FAILED, f.getStatus(), f.getCondition());
        } catch (CancelSignal c) {
            end(g, GoalStatus.CANCELED, ActionStatus.CANCEL, null);
        } catch (VirtualMachineError e) {
            failFatally(g, e);
        } catch (RuntimeException e) {
            LOG.error("goal {} ({}) ended by an internal error", g.getId(), g.getPredicate(), e);
            end(g, GoalStatus.FAILED, ActionStatus.FAIL, new Predicate("exception",
                    new Symbol(e.getClass().getName()), new Symbol(String.valueOf(e.getMessage()))));
        } finally {
            g.interpreter().clearLogContext();
        }
    }

    /** Ends a goal that ran: as said, unless a VirtualMachineError in one of its threads failed it. */
    private void end(Goal g, GoalStatus s, ActionStatus a, Term condition) {
        VirtualMachineError fatal = g.interpreter().getFatalError();
        if (fatal != null) {
            failFatally(g, fatal);
        } else {
            finish(g, s, a, condition);
        }
    }

    /**
     * A VirtualMachineError (out of memory, stack overflow, ...) failed the goal: what it still holds
     * is let go first (the next goals need the memory back), then it ends FAILED with
     * {@code error(Class,"message")}. Tried again a few times when there is no memory even for that.
     */
    private void failFatally(Goal g, VirtualMachineError e) {
        ActionInterpreter interp = g.interpreter();
        for (int attempt = 1; ; attempt++) {
            try {
                interp.releaseAfterError();
                finish(g, GoalStatus.FAILED, ActionStatus.FAIL, VmErrors.condition(e));
                break;
            } catch (VirtualMachineError again) {
                if (attempt == 3) {
                    try {
                        finish(g, GoalStatus.FAILED, ActionStatus.FAIL, null); // ends it, told or not
                    } catch (VirtualMachineError stillNoMemory) {
                        // the goal has ended (its status is set first); only its listeners missed it
                    }
                    return;
                }
                java.util.concurrent.locks.LockSupport.parkNanos(50_000_000L);
            }
        }
        try {
            LOG.warn("goal {} ({}) failed with {}; what it held is released, the other goals go on",
                    g.getId(), g.getPredicate(), e.toString());
            LOG.debug("where goal {} failed", g.getId(), e);
        } catch (VirtualMachineError ignored) {
            // nothing left to log with: the goal's status says it
        }
    }

    private void finish(Goal g, GoalStatus s, ActionStatus a, Term condition) {
        boolean ended;
        synchronized (g.events) {
            // the context tree's root ends first: whoever the goal's end wakes sees it ended too
            ended = !g.getStatus().isTerminated();
            if (ended) {
                g.interpreter().endRoot(a, condition);
                // counted as ended before its end wakes a joiner, who must find the goals beyond the
                // retention forgotten already (true here: a goal's status ends only in this block)
                retain(g.getId());
                if (g.getType() == ExecutionType.SIMULATE && !closed) {
                    // released before the end is seen too: with a bound of 0 no joiner finds the copy.
                    // Not while closing: a goal still running when close gave up on it may read it
                    keepState(g);
                }
                ended = g.finish(s, a, condition);
            }
            if (ended) {
                publish(g);
            }
        }
    }

    /**
     * Keeps at most {@code retention} ended goals (the oldest go first), so that a Goal Manager
     * running for weeks does not grow without bound; goals that have not ended are always kept.
     */
    private void retain(long id) {
        goals.ended(id, retention);
    }

    /** The number of ended goals kept (default {@link #DEFAULT_RETENTION}). */
    public void setRetention(int retention) {
        this.retention = Math.max(1, retention);
    }

    /**
     * Counts an ended SIMULATE goal among those that keep their simulated state; the oldest beyond
     * {@code simulatedStateRetention} release theirs (they stay listed). Only simulated goals come
     * here, so ACT goals' ends take no lock of it.
     */
    private void keepState(Goal g) {
        synchronized (keptStates) {
            keptStates.addLast(g);
            // never more than the ended goals kept: a forgotten goal's copy could not be read anyway
            trimKeptStates(Math.min(simulatedStateRetention, retention));
        }
    }

    /** Releases the oldest kept simulated states until at most {@code keep} remain (under keptStates). */
    private void trimKeptStates(int keep) {
        while (keptStates.size() > keep) {
            keptStates.pollFirst().releaseState();
        }
    }

    /**
     * How many ended SIMULATE goals keep their simulated state (default
     * {@link #DEFAULT_SIMULATED_STATE_RETENTION}; 0: none, released as each ends). Lowering it
     * releases the oldest kept ones at once.
     *
     * @throws IllegalArgumentException when {@code n} is negative
     */
    public void setSimulatedStateRetention(int n) {
        checkSimulatedStateRetention(n);
        synchronized (keptStates) {
            simulatedStateRetention = n;
            trimKeptStates(n);
        }
    }

    /**
     * {@code n}, when it can be a bound on the kept simulated states.
     *
     * @throws IllegalArgumentException when {@code n} is negative
     */
    public static int checkSimulatedStateRetention(int n) {
        if (n < 0) {
            throw new IllegalArgumentException("simulatedStateRetention cannot be negative: " + n
                    + " (0 keeps no simulated state after its goal ends)");
        }
        return n;
    }

    /** How many ended SIMULATE goals keep their simulated state. */
    public int getSimulatedStateRetention() {
        return simulatedStateRetention;
    }

    /** Makes a status change and tells the listeners of it, once, in the order of the changes. */
    private void transition(Goal g, java.util.function.BooleanSupplier change) {
        synchronized (g.events) {
            if (change.getAsBoolean()) {
                publish(g);
            }
        }
    }

    /** Tells the listeners the goal's status now; the snapshot is made only when someone listens. */
    private void publish(Goal g) {
        if (listeners.isEmpty()) {
            return;
        }
        GoalInfo info = g.info();
        for (GoalListener l : listeners) {
            try {
                l.goalChanged(info);
            } catch (RuntimeException | VirtualMachineError e) {
                // one listener (out of memory, say) must not keep the others from hearing of it
                try {
                    LOG.warn("goal listener failed", e);
                } catch (VirtualMachineError ignored) {
                    // nothing left to log with
                }
            }
        }
    }

    public Goal getGoal(long id) {
        return goals.get(id);
    }

    public GoalStatus getGoalStatus(long id) {
        Goal g = goals.get(id);
        return g == null ? GoalStatus.UNKNOWN : g.getStatus();
    }

    public ActionStatus getActionStatus(long id) {
        Goal g = goals.get(id);
        return g == null ? ActionStatus.UNKNOWN : g.getActionStatus();
    }

    /** Waits until the goal is terminal or the timeout passes; its status then (UNKNOWN for an unknown id). */
    public GoalStatus join(long id, long timeoutMillis) {
        Goal g = goals.get(id);
        if (g == null) {
            return GoalStatus.UNKNOWN;
        }
        // a goal thread that waits lets a spare take the queued goals (the one joined, say); a no-op elsewhere
        env.getExecutor().beginBlocking();
        try {
            return g.await(timeoutMillis);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return g.getStatus();
        } finally {
            env.getExecutor().endBlocking();
        }
    }

    /** Cancels a pending or active goal; false when it is unknown or already terminal. */
    public boolean cancel(long id) {
        Goal g = goals.get(id);
        if (g == null || g.getStatus().isTerminated()) {
            return false;
        }
        g.interpreter().cancel();
        if (!g.wasStarted()) {
            finish(g, GoalStatus.CANCELED, ActionStatus.CANCEL, null);
        }
        return true;
    }

    /** Suspends a pending or active goal before its next step; false when unknown or terminal. */
    public boolean suspend(long id) {
        Goal g = goals.get(id);
        if (g == null || g.getStatus().isTerminated()) {
            return false;
        }
        g.interpreter().suspend();
        synchronized (g.events) {
            if (g.getStatus() == GoalStatus.PENDING && !g.wasStarted()) {
                if (g.markSuspended()) {
                    publish(g); // a pending goal is suspended at once
                }
            }
        }
        return true;
    }

    /** Resumes a suspended (or suspending) goal; false when unknown or terminal. */
    public boolean resume(long id) {
        Goal g = goals.get(id);
        if (g == null || g.getStatus().isTerminated()) {
            return false;
        }
        g.interpreter().resume();
        transition(g, g::markResumed);
        return true;
    }

    /** Every goal, in submission order. */
    public List<GoalInfo> getGoals() {
        List<Goal> list = goals.all(); // in id order
        List<GoalInfo> out = new ArrayList<>(list.size());
        for (Goal g : list) {
            out.add(g.info());
        }
        return out;
    }

    public void addListener(GoalListener l) {
        listeners.add(l);
    }

    public void removeListener(GoalListener l) {
        listeners.remove(l);
    }

    /** Cancels every goal that has not ended and waits (up to {@code millis}) for them to end. */
    public void cancelAll(long millis) {
        for (Goal g : goals.all()) {
            if (!g.getStatus().isTerminated()) {
                cancel(g.getId());
            }
        }
        long deadline = System.currentTimeMillis() + millis;
        for (Goal g : goals.all()) {
            long left = deadline - System.currentTimeMillis();
            if (left <= 0) {
                break;
            }
            try {
                g.await(left);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                return;
            }
        }
    }

    /** Cancels and joins every goal, then stops the goal threads. */
    @Override
    public void close() {
        closed = true;
        cancelAll(5_000);
        for (Goal g : goals.all()) {
            finish(g, GoalStatus.CANCELED, ActionStatus.CANCEL, null);
        }
    }
}
