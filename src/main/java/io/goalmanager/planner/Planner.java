package io.goalmanager.planner;

/**
 * A planner: finds a sequence of action calls that leads from a state to a goal. Implementations
 * are thread-safe: goals plan concurrently.
 */
public interface Planner {
    /**
     * Plans for {@code problem} within its time bound.
     *
     * @return the plan, or why there is none ({@link Plan.Outcome}); never null, never throws for
     *         a problem it cannot solve
     */
    Plan plan(PlanningProblem problem);
}
