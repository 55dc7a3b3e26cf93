package io.goalmanager.execution.nodes.statement;

import io.goalmanager.asl.ast.Pos;
import io.goalmanager.execution.ActionContext;
import io.goalmanager.execution.StmtNode;

/** A statement that does nothing (a declaration without initial value). */
public final class NopNode extends StmtNode {
    public NopNode(Pos pos) {
        super(pos);
    }

    @Override
    public void exec(ActionContext ctx) {
        // nothing to do
    }
}
