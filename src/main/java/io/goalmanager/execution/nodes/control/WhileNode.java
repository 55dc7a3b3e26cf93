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
    // as in ForNode: the body's statements run here, so that an iteration compiles as one piece
    private final StmtNode[] statements;

    public WhileNode(ExprNode condition, StmtNode body, boolean doWhile, Pos pos) {
        super(pos);
        this.condition = condition;
        this.body = body;
        this.doWhile = doWhile;
        this.statements = BlockNode.statementsOf(body);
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
            // each statement passes the checkpoint before it runs, as in a block; a body without
            // statements of its own passes it once per iteration, so that the loop can be stopped
            if (statements == null || statements.length == 0) {
                body.exec(ctx);
                checkpoint(ctx);
            } else if (statements.length == 1) {
                checkpoint(ctx);
                try {
                    statements[0].exec(ctx);
                } catch (RuntimeException e) {
                    throw isSignal(e) ? e : failure(e); // as the block does
                }
            } else {
                for (StmtNode st : statements) {
                    checkpoint(ctx);
                    try {
                        st.exec(ctx);
                    } catch (RuntimeException e) {
                        throw isSignal(e) ? e : failure(e);
                    }
                }
            }
        }
    }
}
