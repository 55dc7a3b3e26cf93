package io.goalmanager.testing;

import io.goalmanager.action.ActionStatus;
import io.goalmanager.execution.ContextRecord;
import io.goalmanager.goal.GoalStatus;
import io.goalmanager.state.StateMachine;

import java.util.List;
import java.util.Locale;

/**
 * How one goal went: its statuses, fail condition, context tree and {@code op:log} lines, read
 * when the goal ended (or when waiting for it gave up). {@link #report()} is what a failed
 * assertion shows. Made by {@link TestGoalManager#run(String)}; check it with
 * {@link GoalAssertions#assertThat(GoalRun)}.
 */
public final class GoalRun {
    private final long id;
    private final String goal;
    private final GoalStatus status;
    private final ActionStatus actionStatus;
    private final String failCondition;
    private final ContextRecord contextTree;
    private final List<LogLine> logs;
    private final StateMachine state;
    private final long millis;

    GoalRun(long id, String goal, GoalStatus status, ActionStatus actionStatus, String failCondition,
            ContextRecord contextTree, List<LogLine> logs, StateMachine state, long millis) {
        this.id = id;
        this.goal = goal;
        this.status = status;
        this.actionStatus = actionStatus;
        this.failCondition = failCondition;
        this.contextTree = contextTree;
        this.logs = List.copyOf(logs);
        this.state = state;
        this.millis = millis;
    }

    /** The goal's id in its Goal Manager. */
    public long id() {
        return id;
    }

    /** The goal as submitted, in canonical text: {@code holding(self,mug)}. */
    public String goal() {
        return goal;
    }

    /** The goal's status: terminal unless the wait for it gave up. */
    public GoalStatus status() {
        return status;
    }

    /** The status of the goal's action: {@code SUCCESS}, {@code FAIL_PRECONDITIONS}, ... */
    public ActionStatus actionStatus() {
        return actionStatus;
    }

    /** The fail condition in canonical text ({@code not(visible(mug))}), or null. */
    public String failCondition() {
        return failCondition;
    }

    /** True once the goal has ended (succeeded, failed or was cancelled). */
    public boolean ended() {
        return status.isTerminated();
    }

    /** The root of the goal's context tree: the goal, the actions it ran, their statuses and values. */
    public ContextRecord contextTree() {
        return contextTree;
    }

    /** The {@code op:log} lines of this goal (its async blocks included), in the order logged. */
    public List<LogLine> logs() {
        return logs;
    }

    /** The messages of {@link #logs()}, without levels. */
    public List<String> messages() {
        return logs.stream().map(LogLine::message).toList();
    }

    /**
     * The state the goal acted on: the Goal Manager's, or the simulated copy of a SIMULATE goal;
     * null when that goal had released its copy (see {@code Goal.isStateReleased()}).
     */
    public StateMachine state() {
        return state;
    }

    /**
     * True when {@code query} holds in {@link #state()} now.
     *
     * @throws IllegalStateException when the simulated goal had released its state
     */
    public boolean believes(String query) {
        if (state == null) {
            throw new IllegalStateException("goal " + id + " " + goal + " had released its simulated state"
                    + " (too many simulated goals ended after it; see simulatedStateRetention)");
        }
        return state.holds(query);
    }

    /** Milliseconds from submitting the goal to reading it. */
    public long millis() {
        return millis;
    }

    /** One line: {@code goal 3 holding(self,mug): FAILED, action FAIL_PRECONDITIONS, not(on(table,mug)), 14 ms}. */
    public String summary() {
        StringBuilder sb = new StringBuilder("goal ").append(id).append(' ').append(goal).append(": ")
                .append(status).append(", action ").append(actionStatus);
        if (failCondition != null) {
            sb.append(", fail condition ").append(failCondition);
        }
        sb.append(String.format(Locale.ROOT, ", %d ms", millis));
        return sb.toString();
    }

    /**
     * The summary, the context tree (every action with its status, fail condition and bound
     * variables) and the goal's {@code op:log} lines.
     */
    public String report() {
        String rootLine = null;
        if (ended()) {
            rootLine = "goal " + contextTree.getText() + "  " + actionStatus
                    + (failCondition == null ? "" : "  " + failCondition) + "  " + millis + " ms";
        }
        return summary() + "\ncontext tree:\n" + ContextTreeText.render(contextTree, rootLine, "  ")
                + "op:log lines of goal " + id + ":\n" + ContextTreeText.logs(logs, "  ");
    }

    @Override
    public String toString() {
        return summary();
    }
}
