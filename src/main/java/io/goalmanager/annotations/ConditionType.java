package io.goalmanager.annotations;

/** When a condition must hold. */
public enum ConditionType {
    /** Before the action runs. */
    PRE,
    /** All the time the action runs. */
    OVERALL,
    /** Checked like PRE; its failure status is FAIL_OBLIGATIONS. */
    OBLIGATION
}
