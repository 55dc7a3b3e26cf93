package io.goalmanager.goal;

import io.goalmanager.action.ActionStatus;
import io.goalmanager.execution.ActionInterpreter;
import io.goalmanager.execution.ContextRecord;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.state.StateMachine;

import java.util.ArrayList;
import java.util.List;

/**
 * A submitted goal and its execution. Status changes are atomic; a terminal status (SUCCEEDED,
 * FAILED, CANCELED) never changes again.
 */
public final class Goal {
    private final long id;
    private final Predicate predicate;
    private final Symbol actor;
    private final ExecutionType type;
    private final ActionInterpreter interpreter;
    private final long submitted = System.currentTimeMillis();
    private volatile GoalStatus status = GoalStatus.PENDING;
    private volatile ActionStatus finalActionStatus;
    private volatile Term failCondition;
    private volatile long started;
    private volatile long ended;
    private boolean suspendWhilePending;
    private boolean wasStarted;
    // copied on write by recordPlan: most goals never plan, and an empty List.of() costs nothing
    private volatile List<GoalPlan> plans = List.of();
    // the goal's and actor's text, written out once: every snapshot carries them (one per transition
    // with a listener, one per answer about the goal), and the terms never change; a racy first write
    // only writes the same text twice
    private String predicateText;
    private String actorText;

    Goal(long id, Predicate predicate, Symbol actor, ExecutionType type, ActionInterpreter interpreter) {
        this.id = id;
        this.predicate = predicate;
        this.actor = actor;
        this.type = type;
        this.interpreter = interpreter;
    }

    public long getId() {
        return id;
    }

    public Predicate getPredicate() {
        return predicate;
    }

    public Symbol getActor() {
        return actor;
    }

    public ExecutionType getType() {
        return type;
    }

    public GoalStatus getStatus() {
        return status;
    }

    /** The fail condition once failed, else null. */
    public Term getFailCondition() {
        return failCondition;
    }

    /** The goal's context tree (actions called, their statuses). */
    public ContextRecord getContextTree() {
        return interpreter.getRoot();
    }

    /**
     * The state this goal acts on: the Goal Manager's own for an ACT goal; for a SIMULATE goal its
     * simulated copy, readable after the goal's end while the goal is among the last ended
     * simulated goals that keep theirs ({@code GoalManagerImpl.Builder.simulatedStateRetention},
     * default 1,000). After that the copy is released and this answers {@code null}, while the goal
     * itself (status, times, context tree, plans) stays known; {@link #isStateReleased()} says which.
     * Hold on to the returned state machine (or {@code copy()} it) to keep it longer.
     */
    public StateMachine getState() {
        return interpreter.getState();
    }

    /**
     * True when this SIMULATE goal's simulated state has been released (so {@link #getState()} is
     * null): too many simulated goals ended after it. Always false for an ACT goal.
     */
    public boolean isStateReleased() {
        return type == ExecutionType.SIMULATE && interpreter.getState() == null;
    }

    /** Lets go of a SIMULATE goal's simulated state (nothing for an ACT goal, which acts on the real one). */
    void releaseState() {
        if (type == ExecutionType.SIMULATE) {
            interpreter.releaseState();
        }
    }

    ActionInterpreter interpreter() {
        return interpreter;
    }

    /** The status of the goal's action: the running top-level action, or the final one. */
    public ActionStatus getActionStatus() {
        ActionStatus f = finalActionStatus;
        if (f != null) {
            return f;
        }
        if (status == GoalStatus.PENDING) {
            return ActionStatus.INITIALIZED;
        }
        if (status == GoalStatus.SUSPENDED && !wasStarted) {
            return ActionStatus.SUSPEND;
        }
        List<ContextRecord> top = interpreter.getRoot().getChildren();
        for (int i = top.size() - 1; i >= 0; i--) {
            ContextRecord r = top.get(i);
            if (r.getKind() == ContextRecord.Kind.ACTION) {
                ActionStatus s = r.getStatus();
                return status == GoalStatus.SUSPENDED && !s.isTerminated() ? ActionStatus.SUSPEND : s;
            }
        }
        return status == GoalStatus.SUSPENDED ? ActionStatus.SUSPEND : ActionStatus.INITIALIZED;
    }

    public GoalInfo info() {
        Term fc = failCondition;
        String text = predicateText;
        if (text == null) {
            text = predicate.toString();
            predicateText = text;
        }
        String by = actorText;
        if (by == null) {
            by = actor.toString();
            actorText = by;
        }
        return new GoalInfo(id, text, by, type, status, getActionStatus(),
                fc == null ? null : fc.toString(), submitted, started, ended, getPlan());
    }

    // ------------------------------------------------------------------ plans

    /** Every plan made for this goal (its own state and its {@code goal:} steps), oldest first. */
    public List<GoalPlan> getPlans() {
        return plans;
    }

    /** The steps of the latest plan found for this goal, empty when none was. */
    public List<String> getPlan() {
        List<GoalPlan> list = plans;
        for (int i = list.size() - 1; i >= 0; i--) {
            GoalPlan p = list.get(i);
            if (p.found()) {
                return p.steps();
            }
        }
        return List.of();
    }

    /** Adds a plan (called by the planner while the goal runs). */
    public void recordPlan(GoalPlan plan) {
        synchronized (this) {
            List<GoalPlan> next = new ArrayList<>(plans);
            next.add(plan);
            plans = List.copyOf(next);
        }
    }

    // ------------------------------------------------------------------ transitions
    // Each says whether the status changed, so that listeners hear of every change exactly once
    // (BasicGoalManager makes the change and publishes the snapshot under `events`).

    /** Serialises a goal's status changes with the publication of their events. */
    final Object events = new Object();

    /** PENDING -> ACTIVE (stays SUSPENDED when a suspend came first); false when nothing changed. */
    synchronized boolean start() {
        if (status.isTerminated()) {
            return false;
        }
        started = System.currentTimeMillis();
        wasStarted = true;
        GoalStatus before = status;
        status = suspendWhilePending ? GoalStatus.SUSPENDED : GoalStatus.ACTIVE;
        return before != status;
    }

    /** True once a goal thread took the goal (even when it ended before doing anything). */
    synchronized boolean wasStarted() {
        return wasStarted;
    }

    synchronized boolean markSuspended() {
        if (status.isTerminated() || status == GoalStatus.SUSPENDED) {
            return false;
        }
        if (!wasStarted) {
            suspendWhilePending = true;
        }
        status = GoalStatus.SUSPENDED;
        return true;
    }

    synchronized boolean markResumed() {
        if (status.isTerminated()) {
            return false;
        }
        suspendWhilePending = false;
        if (status != GoalStatus.SUSPENDED) {
            return false;
        }
        status = wasStarted ? GoalStatus.ACTIVE : GoalStatus.PENDING;
        return true;
    }

    /** Ends the goal; false when it had already ended (the first end wins). */
    synchronized boolean finish(GoalStatus s, ActionStatus actionStatus, Term condition) {
        if (status.isTerminated()) {
            return false;
        }
        failCondition = condition;
        finalActionStatus = actionStatus;
        ended = System.currentTimeMillis();
        status = s;
        notifyAll();
        return true;
    }

    /** Waits until terminal or {@code timeoutMillis} pass (0 or negative: no wait); the status then. */
    synchronized GoalStatus await(long timeoutMillis) throws InterruptedException {
        long deadline = System.currentTimeMillis() + timeoutMillis;
        while (!status.isTerminated()) {
            long left = deadline - System.currentTimeMillis();
            if (left <= 0) {
                break;
            }
            wait(left);
        }
        return status;
    }

    @Override
    public String toString() {
        return "goal " + id + " " + predicate + " " + status;
    }
}
