package io.goalmanager.goal;

/** The state of the execution of an action ({@code docs/semantics.md#statuses}). */
public enum ActionStatus {
    /** The action is not found. */
    UNKNOWN,
    /** Execution of the action just started. */
    INITIALIZED,
    /** Execution of the action is approved. */
    APPROVED,
    /** Execution of the action is in progress. */
    PROGRESS,
    /** Observable effects are being verified. */
    VERIFYING_EFFECTS,
    /** The action executed successfully. */
    SUCCESS,
    /** Execution failed. */
    FAIL,
    /** The action is not permitted, or no permissible action was found. */
    FAIL_FORBIDDEN,
    /** Pre-conditions of the action do not hold. */
    FAIL_PRECONDITIONS,
    /** Overall conditions of the action do not hold. */
    FAIL_OVERALLCONDITIONS,
    /** Post-conditions do not hold (the observation of effects failed). */
    FAIL_POSTCONDITIONS,
    /** Obligation conditions of the action do not hold. */
    FAIL_OBLIGATIONS,
    /** The action could not be found. */
    FAIL_NOTFOUND,
    /** An ancestor action failed. */
    FAIL_ANCESTOR,
    /** A child action failed. */
    FAIL_CHILD,
    /** The action failed because of a syntax error in a script. */
    FAIL_SYNTAX,
    /** The action returned a value that is not of the declared type. */
    FAIL_RETURNVALUE,
    /** The action is cancelled. */
    CANCEL,
    /** Execution of the action is suspended. */
    SUSPEND;

    /** True for every FAIL_* status and FAIL. */
    public boolean isFailure() {
        return name().startsWith("FAIL");
    }

    /** True once the action has ended: success, failure or cancel. */
    public boolean isTerminated() {
        return this == SUCCESS || this == CANCEL || isFailure();
    }

    /**
     * Parses a status name in any case ({@code FAIL_PRECONDITIONS}, {@code fail_preconditions}, as
     * DIARC scripts write both); null when there is no such status.
     */
    public static ActionStatus byName(String name) {
        if (name == null) {
            return null;
        }
        for (ActionStatus s : VALUES) {
            if (s.name().equals(name)) {
                return s;
            }
        }
        for (ActionStatus s : VALUES) {
            if (s.name().equalsIgnoreCase(name)) {
                return s;
            }
        }
        return null;
    }

    private static final ActionStatus[] VALUES = values();
}
