package io.goalmanager.goal;

/** How a goal is executed. */
public enum ExecutionType {
    /** For real: primitives run, the real state changes. */
    ACT,
    /** On a copy of the state: primitives are not invoked (their effects are assumed), the real state is untouched. */
    SIMULATE
}
