package io.goalmanager.execution.nodes.statement;

import io.goalmanager.asl.ast.Pos;
import io.goalmanager.execution.ActionContext;
import io.goalmanager.execution.ExprNode;
import io.goalmanager.execution.StmtNode;

/** {@code (!a, !b) = act:f();}: the return values in order. */
public final class AssignManyNode extends StmtNode {
    private final int[] slots;
    private final ExprNode value;

    public AssignManyNode(int[] slots, ExprNode value, Pos pos) {
        super(pos);
        this.slots = slots;
        this.value = value;
    }

    @Override
    public void exec(ActionContext ctx) {
        Object[] values = values(value.eval(ctx));
        for (int i = 0; i < slots.length; i++) {
            store(ctx, slots[i], i < values.length ? values[i] : null);
        }
    }
}
