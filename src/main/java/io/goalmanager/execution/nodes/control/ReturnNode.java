package io.goalmanager.execution.nodes.control;

import io.goalmanager.asl.ast.Pos;
import io.goalmanager.execution.ActionContext;
import io.goalmanager.execution.StmtNode;
import io.goalmanager.goal.ActionStatus;

/** return. */
public final class ReturnNode extends StmtNode {
    public ReturnNode(Pos pos) {
        super(pos);
    }

    @Override
    public void exec(ActionContext ctx) {
        throw exit(ActionStatus.SUCCESS, null);
    }
}
