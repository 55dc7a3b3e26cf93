package io.goalmanager.state;

/** Told of every change of a StateMachine, after it happened, on the thread that made it. Must be quick. */
@FunctionalInterface
public interface StateListener {
    void stateChanged(StateChange change);
}
