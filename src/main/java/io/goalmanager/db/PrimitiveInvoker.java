package io.goalmanager.db;

import io.goalmanager.fol.Symbol;

import java.util.concurrent.Future;

/**
 * Runs a primitive whose code is not a Java method of this process (a component attached from
 * another process, {@code io.goalmanager.remote}): the interpreter starts the call and waits for
 * it as for a method, and cancels it when the goal is cancelled, the action times out or its
 * overall conditions stop holding.
 */
@FunctionalInterface
public interface PrimitiveInvoker {
    /**
     * Starts a call; never blocks for long. The call completes with the return value (for an
     * observer, a {@code List<Map<Variable, Symbol>>} of solutions), or exceptionally with an
     * {@code ActionFailure} for a failure status.
     *
     * @param goalId the calling goal
     * @param actor  the acting agent
     * @param args   the inputs, in the order of the entry's roles
     */
    Call start(long goalId, Symbol actor, Object[] args);

    /** A running call. {@code cancel(true)} stops it; cancelling one that has ended does nothing. */
    interface Call extends Future<Object> {
        /** True when the call can pause while its goal is suspended ({@link #suspend()}). */
        default boolean isSuspendable() {
            return false;
        }

        /** The calling goal was suspended: pause. Only called when {@link #isSuspendable()}. */
        default void suspend() {
        }

        /** The calling goal was resumed: go on. */
        default void resume() {
        }
    }
}
