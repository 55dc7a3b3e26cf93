package io.goalmanager.annotations;

/** When an effect applies. */
public enum EffectType {
    /** From the start of the action, whatever its outcome. */
    ALWAYS,
    /** At the end of the action, if it succeeds. */
    SUCCESS,
    /** From the moment the action fails. */
    FAILURE,
    /** If the action is not performed (cancelled). */
    NONPERF
}
