package io.goalmanager.goal;

/** The state of the execution of a goal ({@code docs/semantics.md#statuses}). */
public enum GoalStatus {
    /** The goal is not found. */
    UNKNOWN,
    /** Submitted but not yet being executed. */
    PENDING,
    /** Execution of the goal is in progress. */
    ACTIVE,
    /** Execution of the goal has been suspended. */
    SUSPENDED,
    /** Execution of the goal has been cancelled. */
    CANCELED,
    /** The goal executed successfully. */
    SUCCEEDED,
    /** Execution failed. */
    FAILED;

    /** True for CANCELED, SUCCEEDED and FAILED: the status never changes again. */
    public boolean isTerminated() {
        return this == CANCELED || this == SUCCEEDED || this == FAILED;
    }

    public boolean isFailure() {
        return this == FAILED;
    }
}
