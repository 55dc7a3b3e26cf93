package io.goalmanager.execution.nodes.statement;

import io.goalmanager.asl.ast.Pos;
import io.goalmanager.execution.ActionContext;
import io.goalmanager.execution.ExprNode;
import io.goalmanager.execution.StmtNode;

/** A call whose value is dropped. */
public final class EvalNode extends StmtNode {
    private final ExprNode expr;

    public EvalNode(ExprNode expr, Pos pos) {
        super(pos);
        this.expr = expr;
    }

    @Override
    public void exec(ActionContext ctx) {
        expr.eval(ctx);
    }
}
