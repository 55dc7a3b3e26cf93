package io.goalmanager.execution.nodes.control;

import io.goalmanager.asl.ast.Pos;
import io.goalmanager.execution.ActionContext;
import io.goalmanager.execution.StmtNode;

/** A sequence of statements, each preceded by the checkpoint (cancel, suspend, timeout, overall). */
public final class BlockNode extends StmtNode {
    private final StmtNode[] stmts;

    public BlockNode(StmtNode[] stmts, Pos pos) {
        super(pos);
        this.stmts = stmts;
    }

    @Override
    public void exec(ActionContext ctx) {
        for (StmtNode s : stmts) {
            checkpoint(ctx);
            try {
                s.exec(ctx);
            } catch (RuntimeException e) {
                // a bug or bad value in one step fails the step, not the goal manager
                throw isSignal(e) ? e : failure(e);
            }
        }
    }

    /** The statements of {@code body} when it is a block, else null (loops run them without the block's call). */
    static StmtNode[] statementsOf(StmtNode body) {
        return body instanceof BlockNode ? ((BlockNode) body).stmts : null;
    }
}
