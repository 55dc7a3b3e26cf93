package io.goalmanager.asl.ast;

/**
 * An {@code onInterrupt} hook: the call to make when the goal running the action is cancelled,
 * suspended or resumed. {@code resume : reset;} is a hook with a null call and {@code reset} true.
 */
public record InterruptHook(Kind kind, Expr.Call call, boolean reset) {
    /** When the hook runs. */
    public enum Kind { CANCEL, SUSPEND, RESUME }
}
