package io.goalmanager.goal;

/** Told of every change of a goal's status (on the thread that made it). Must be quick. */
@FunctionalInterface
public interface GoalListener {
    void goalChanged(GoalInfo goal);
}
