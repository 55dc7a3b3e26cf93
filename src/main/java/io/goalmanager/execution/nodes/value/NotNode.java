package io.goalmanager.execution.nodes.value;

import io.goalmanager.execution.ActionContext;
import io.goalmanager.execution.ExprNode;

/** {@code ~e}. */
public final class NotNode extends ExprNode {
    private final ExprNode operand;

    public NotNode(ExprNode operand) {
        this.operand = operand;
    }

    @Override
    public Object eval(ActionContext ctx) {
        return !operand.test(ctx);
    }
}
