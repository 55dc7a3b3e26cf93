package io.goalmanager.execution.nodes.value;

import io.goalmanager.execution.ActionContext;
import io.goalmanager.execution.ExprNode;

/** {@code a || b || ...}, short-circuit. */
public final class OrNode extends ExprNode {
    private final ExprNode[] operands;

    public OrNode(ExprNode[] operands) {
        this.operands = operands;
    }

    @Override
    public Object eval(ActionContext ctx) {
        for (ExprNode e : operands) {
            if (e.test(ctx)) {
                return true;
            }
        }
        return false;
    }
}
