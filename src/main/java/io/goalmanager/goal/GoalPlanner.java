package io.goalmanager.goal;

import io.goalmanager.execution.ActionContext;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;

/**
 * The hook through which {@link GoalResolver} plans ({@code docs/planning.md}): called for a state goal that no single permissible
 * action reaches now, and for a conjunction {@code and(p, q, ...)}. The implementation lives in
 * {@code io.goalmanager.planner}.
 */
public interface GoalPlanner {
    /**
     * Reaches {@code goal} for {@code actor} within {@code ctx} by a sequence of actions; returns
     * normally when the goal holds.
     *
     * @param noPlanStatus the status to fail with when no plan is found before anything has run:
     *                     the one {@code docs/semantics.md#state-goals} gives for the goal without planning
     * @throws io.goalmanager.execution.ActionFailure with {@code noPlanStatus} and the condition
     *         {@code not(plan(GOAL))} (or {@code timeout(plan(GOAL))}) when there is no plan; with the
     *         last failing step's status and condition when a plan was started but could not be
     *         carried out, replans included
     */
    void achieve(ActionContext ctx, Predicate goal, Symbol actor, ActionStatus noPlanStatus);
}
