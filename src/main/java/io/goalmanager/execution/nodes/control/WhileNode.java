package io.goalmanager.execution.nodes.control;

import io.goalmanager.asl.ast.Pos;
import io.goalmanager.execution.ActionContext;
import io.goalmanager.execution.ExprNode;
import io.goalmanager.execution.StmtNode;

/** while (c) {..} and do {..} while (c). */
public final class WhileNode extends StmtNode {
    private final ExprNode condition;
    private final StmtNode body;
    private final boolean doWhile;

    public WhileNode(ExprNode condition, StmtNode body, boolean doWhile, Pos pos) {
        super(pos);
        this.condition = condition;
        this.body = body;
        this.doWhile = doWhile;
    }

    @Override
    public void exec(ActionContext ctx) {
        if (doWhile) {
            do {
                body.exec(ctx);
                checkpoint(ctx);
            } while (condition.test(ctx));
            return;
        }
        while (condition.test(ctx)) {
            body.exec(ctx);
            checkpoint(ctx);
        }
    }
}
