package io.goalmanager.selector;

import io.goalmanager.db.ActionDatabase;
import io.goalmanager.fol.Predicate;
import io.goalmanager.state.StateMachine;

import java.util.List;

/**
 * Chooses the action to run for a state goal among the permissible candidates (not forbidden,
 * pre-conditions holding now). Implementations need a public no-argument constructor to be named
 * with {@code -selector CLASS}.
 */
public interface ActionSelector {
    /**
     * @param goal       the state to reach
     * @param candidates permissible candidates in load order, never empty
     * @param state      the state the goal acts on (read only)
     * @return the chosen candidate, or null to choose none (the goal then fails with FAIL_FORBIDDEN)
     */
    ActionDatabase.Candidate select(Predicate goal, List<ActionDatabase.Candidate> candidates, StateMachine state);
}
