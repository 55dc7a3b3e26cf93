package io.goalmanager.execution.nodes.value;

import io.goalmanager.execution.ActionContext;
import io.goalmanager.execution.ExprNode;
import io.goalmanager.execution.Values;

/** A constant. */
public final class ConstNode extends ExprNode {
    private final Object value;

    public ConstNode(Object value) {
        this.value = value;
    }

    @Override
    public Object eval(ActionContext ctx) {
        return value;
    }

    @Override
    public boolean test(ActionContext ctx) {
        return Values.truth(value);
    }
}
