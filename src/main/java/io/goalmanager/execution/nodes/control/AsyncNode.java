package io.goalmanager.execution.nodes.control;

import io.goalmanager.execution.ActionContext;
import io.goalmanager.execution.ExprNode;
import io.goalmanager.execution.StmtNode;

/** {@code async { ... }}: starts the block concurrently on a snapshot of the variables; gives its id. */
public final class AsyncNode extends ExprNode {
    private final StmtNode body;

    public AsyncNode(StmtNode body) {
        this.body = body;
    }

    @Override
    public Object eval(ActionContext ctx) {
        return startAsync(ctx, body);
    }
}
