package io.goalmanager.execution;

import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;

/**
 * Reaches a goal from inside a running goal ({@code goal:p(x)} in a script, or a goal's top
 * level): decides between an action signature and a state, selects and runs the action. Given by
 * the goal layer.
 */
public interface GoalSolver {
    /**
     * Achieves {@code goal} for {@code actor} within {@code ctx}; returns normally when it holds,
     * throws {@link ActionFailure} (with the failure status) when it cannot be reached.
     */
    void achieve(ActionContext ctx, Predicate goal, Symbol actor);
}
