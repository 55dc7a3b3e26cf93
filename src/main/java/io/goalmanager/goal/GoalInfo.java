package io.goalmanager.goal;

import io.goalmanager.action.ActionStatus;

/**
 * A snapshot of a goal: what it is, for whom, how far it got.
 *
 * @param failCondition the fail condition as text, or null
 * @param submitted     epoch milliseconds
 * @param started       epoch milliseconds, 0 while pending
 * @param ended         epoch milliseconds, 0 until terminal
 * @param plan          the steps of the goal's latest plan ({@code unstack(self,c,a)}, ...), empty
 *                      when it was reached without planning (see {@link Goal#getPlans()})
 */
public record GoalInfo(long id, String goal, String actor, ExecutionType type, GoalStatus status,
                       ActionStatus actionStatus, String failCondition, long submitted, long started, long ended,
                       java.util.List<String> plan) {
    public GoalInfo {
        plan = plan == null ? java.util.List.of() : java.util.List.copyOf(plan);
    }

    /** A snapshot without a plan (the form before planning existed). */
    public GoalInfo(long id, String goal, String actor, ExecutionType type, GoalStatus status,
                    ActionStatus actionStatus, String failCondition, long submitted, long started, long ended) {
        this(id, goal, actor, type, status, actionStatus, failCondition, submitted, started, ended, java.util.List.of());
    }
}
