package io.goalmanager.goal;

import java.util.List;

/**
 * One plan made for a goal (see {@code docs/planning.md}): the first plan, or a replan after a
 * step failed or the state changed. Immutable.
 *
 * @param number         1 for the first plan of the goal, 2, 3, ... for the replans
 * @param goal           the state planned for, as text ({@code and(on(a,b),on(b,c))})
 * @param outcome        {@code FOUND}, {@code NO_PLAN} (proved: no plan exists), {@code TIMEOUT}
 *                       (none found within the time bound) or {@code FAILED} (the planner failed)
 * @param steps          the action calls, in order: {@code unstack(self,c,a)}; empty unless FOUND
 * @param reason         why it was made: {@code no permissible action}, {@code step 2 failed: ...},
 *                       {@code state changed before step 3: ...}
 * @param after          ids of goals whose plans this one waits for (conflicting plans are ordered)
 * @param planningMillis time spent planning
 * @param time           when it was made, epoch milliseconds
 */
public record GoalPlan(int number, String goal, String outcome, List<String> steps, String reason, List<Long> after,
                       long planningMillis, long time) {
    public GoalPlan {
        steps = List.copyOf(steps);
        after = List.copyOf(after);
    }

    /** True when a plan was found. */
    public boolean found() {
        return "FOUND".equals(outcome);
    }
}
