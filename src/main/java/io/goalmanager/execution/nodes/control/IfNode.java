package io.goalmanager.execution.nodes.control;

import io.goalmanager.asl.ast.Pos;
import io.goalmanager.execution.ActionContext;
import io.goalmanager.execution.ExprNode;
import io.goalmanager.execution.StmtNode;

/** if / elseif / else. */
public final class IfNode extends StmtNode {
    private final ExprNode[] conditions;
    private final StmtNode[] bodies;
    private final StmtNode otherwise;

    /** {@code otherwise} is null without else. */
    public IfNode(ExprNode[] conditions, StmtNode[] bodies, StmtNode otherwise, Pos pos) {
        super(pos);
        this.conditions = conditions;
        this.bodies = bodies;
        this.otherwise = otherwise;
    }

    @Override
    public void exec(ActionContext ctx) {
        for (int i = 0; i < conditions.length; i++) {
            if (conditions[i].test(ctx)) {
                bodies[i].exec(ctx);
                return;
            }
        }
        if (otherwise != null) {
            otherwise.exec(ctx);
        }
    }
}
