package io.goalmanager.execution;

/** An expression of a compiled script; {@link #test} gives its truth (a failure is false). */
public abstract class ExprNode extends Node {
    protected ExprNode() {
    }

    /** The value: a Java value, a {@link io.goalmanager.fol.Symbol}, or several return values of a call. */
    public abstract Object eval(ActionContext ctx);

    /** The truth of the value; false when evaluating it fails. */
    public boolean test(ActionContext ctx) {
        try {
            return Values.truth(eval(ctx));
        } catch (ActionFailure f) {
            return false;
        }
    }
}
