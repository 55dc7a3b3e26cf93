package io.goalmanager.db;

import io.goalmanager.fol.Symbol;
import io.goalmanager.state.StateMachine;

/**
 * What a primitive may learn about the step that calls it. A primitive whose first parameter has
 * this type gets it injected (it is not a role); such a primitive runs on the goal's own thread
 * and also in simulations, acting on the goal's state (the copy, for a simulated goal). The Goal
 * Manager's built-in actions ({@code act:assertBelief}, {@code act:queryBelief}, ...) are written so.
 */
public interface CallContext {
    /** The state the calling goal acts on. */
    StateMachine getState();

    /** The calling goal. */
    long getGoalId();

    /** The actor of the calling action. */
    Symbol getActor();

    /** True inside a simulated goal. */
    boolean isSimulation();
}
