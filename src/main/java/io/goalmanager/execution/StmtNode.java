package io.goalmanager.execution;

import io.goalmanager.asl.ast.Pos;

/** A statement of a compiled script (the node classes are in {@code io.goalmanager.execution.nodes}). */
public abstract class StmtNode extends Node {
    /** Where the statement is written. */
    protected final Pos pos;

    protected StmtNode(Pos pos) {
        this.pos = pos;
    }

    /** Runs the statement; a failure, an exit or a cancel is thrown. */
    public abstract void exec(ActionContext ctx);
}
