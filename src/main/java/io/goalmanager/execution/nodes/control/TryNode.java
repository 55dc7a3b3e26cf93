package io.goalmanager.execution.nodes.control;

import io.goalmanager.asl.ast.Pos;
import io.goalmanager.execution.ActionContext;
import io.goalmanager.execution.ActionFailure;
import io.goalmanager.execution.CancelSignal;
import io.goalmanager.execution.StmtNode;
import io.goalmanager.fol.Justification;
import io.goalmanager.goal.ActionStatus;

/** try / catch / finally ({@code docs/semantics.md#failure}). */
public final class TryNode extends StmtNode {
    private final StmtNode body;
    private final CatchNode[] catches;
    private final StmtNode finallyBlock;

    /** {@code finallyBlock} is null without finally. */
    public TryNode(StmtNode body, CatchNode[] catches, StmtNode finallyBlock, Pos pos) {
        super(pos);
        this.body = body;
        this.catches = catches;
        this.finallyBlock = finallyBlock;
    }

    @Override
    public void exec(ActionContext ctx) {
        RuntimeException pending = null;
        try {
            body.exec(ctx);
        } catch (ActionFailure f) {
            CatchNode c = match(f.getStatus());
            if (c == null) {
                pending = f;
            } else {
                if (c.slot >= 0) {
                    // the fail condition; a variable declared Justification gets it as one (DIARC)
                    slots(ctx)[c.slot] = slotType(ctx, c.slot) == Justification.class
                            ? Justification.ofFailure(f.getCondition()) : f.getCondition();
                }
                try {
                    c.body.exec(ctx);
                } catch (RuntimeException again) {
                    pending = again;
                }
            }
        } catch (CancelSignal cancel) {
            pending = cancel;
            CatchNode c = match(ActionStatus.CANCEL);
            if (c != null) {
                // catch(CANCEL) cleans up; the cancel still completes afterwards
                enterShield(ctx);
                try {
                    c.body.exec(ctx);
                } catch (RuntimeException ignored) {
                    // the goal is being cancelled anyway
                } finally {
                    exitShield(ctx);
                }
            }
        } catch (RuntimeException other) {
            pending = other; // exit, return
        }
        if (finallyBlock != null) {
            enterShield(ctx);
            try {
                finallyBlock.exec(ctx);
            } catch (RuntimeException f) {
                if (!(pending instanceof CancelSignal)) {
                    pending = f; // a failure in finally replaces the earlier outcome
                }
            } finally {
                exitShield(ctx);
            }
        }
        if (pending != null) {
            throw pending;
        }
    }

    private CatchNode match(ActionStatus s) {
        for (CatchNode c : catches) {
            if (c.status == null ? s != ActionStatus.CANCEL : c.status == s) {
                return c;
            }
        }
        return null;
    }
}
