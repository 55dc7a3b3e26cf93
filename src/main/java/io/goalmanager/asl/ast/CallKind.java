package io.goalmanager.asl.ast;

/** The kinds of call specification. */
public enum CallKind {
    /** {@code act:} an action (script or primitive), with conditions and effects. */
    ACT("act"),
    /** {@code op:} an operator of the operator library. */
    OP("op"),
    /** {@code tsc:} a primitive called directly by method name: no conditions, effects or selection. */
    TSC("tsc"),
    /** {@code goal:} (formerly {@code state:}) a sub-goal: a state to reach or an action signature. */
    GOAL("goal"),
    /** {@code obs:} an observation: true when an observer sees the predicate hold. */
    OBS("obs");

    private final String keyword;

    CallKind(String keyword) {
        this.keyword = keyword;
    }

    /** The keyword as written before the colon. */
    public String keyword() {
        return keyword;
    }
}
