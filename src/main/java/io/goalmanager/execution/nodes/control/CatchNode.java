package io.goalmanager.execution.nodes.control;

import io.goalmanager.execution.StmtNode;
import io.goalmanager.goal.ActionStatus;

/** One catch clause of a {@link TryNode}: a status (null: any failure), the variable for the fail condition (-1: none). */
public final class CatchNode {
    final ActionStatus status;
    final int slot;
    final StmtNode body;

    public CatchNode(ActionStatus status, int slot, StmtNode body) {
        this.status = status;
        this.slot = slot;
        this.body = body;
    }
}
