package io.goalmanager.asl.ast;

/** How a condition or effect is checked: observed, inferred from the belief, or whichever is possible. */
public enum Observability {
    /** Observed when an observer exists, otherwise inferred ({@code pre : p}). */
    DEFAULT,
    /** Only observed; fails when no observer can decide it ({@code pre true : p}, {@code pre obs : p}). */
    OBSERVE,
    /** Only inferred from the belief, never observed ({@code pre false : p}, {@code pre infer : p}). */
    INFER
}
