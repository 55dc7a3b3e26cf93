package io.goalmanager.execution.nodes.statement;

import io.goalmanager.asl.ast.Pos;
import io.goalmanager.execution.ActionContext;
import io.goalmanager.execution.ExprNode;
import io.goalmanager.execution.StmtNode;

/** {@code !x = value;} converted to the variable's declared type. */
public final class AssignNode extends StmtNode {
    private final int slot;
    private final ExprNode value;

    public AssignNode(int slot, ExprNode value, Pos pos) {
        super(pos);
        this.slot = slot;
        this.value = value;
    }

    @Override
    public void exec(ActionContext ctx) {
        store(ctx, slot, single(value.eval(ctx)));
    }
}
