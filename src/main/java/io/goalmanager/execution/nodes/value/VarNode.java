package io.goalmanager.execution.nodes.value;

import io.goalmanager.execution.ActionContext;
import io.goalmanager.execution.ExprNode;

/** A variable's value (null while unbound). */
public final class VarNode extends ExprNode {
    private final int slot;

    public VarNode(int slot) {
        this.slot = slot;
    }

    @Override
    public Object eval(ActionContext ctx) {
        return slots(ctx)[slot];
    }
}
