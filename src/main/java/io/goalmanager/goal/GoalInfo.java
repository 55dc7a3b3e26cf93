package io.goalmanager.goal;

/**
 * A snapshot of a goal: what it is, for whom, how far it got.
 *
 * @param failCondition the fail condition as text, or null
 * @param submitted     epoch milliseconds
 * @param started       epoch milliseconds, 0 while pending
 * @param ended         epoch milliseconds, 0 until terminal
 */
public record GoalInfo(long id, String goal, String actor, ExecutionType type, GoalStatus status,
                       ActionStatus actionStatus, String failCondition, long submitted, long started, long ended) {
}
