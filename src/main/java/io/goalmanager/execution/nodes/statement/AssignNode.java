package io.goalmanager.execution.nodes.statement;

import io.goalmanager.asl.ast.Pos;
import io.goalmanager.execution.ActionContext;
import io.goalmanager.execution.ExprNode;
import io.goalmanager.execution.StmtNode;

/** {@code !x = value;} converted to the variable's declared type. */
public final class AssignNode extends StmtNode {
    private final int slot;
    private final Class<?> type;
    private final ExprNode value;

    /** {@code type}: the slot's declared type, boxed ({@code Object} when undeclared). */
    public AssignNode(int slot, Class<?> type, ExprNode value, Pos pos) {
        super(pos);
        this.slot = slot;
        this.type = type;
        this.value = value;
    }

    @Override
    public void exec(ActionContext ctx) {
        Object v = single(value.eval(ctx));
        // a value of exactly the declared class (or any value of an untyped variable) is stored as
        // it is, which is what the conversion would do; everything else goes through it
        if (type == Object.class || v != null && v.getClass() == type) {
            slots(ctx)[slot] = v;
        } else {
            store(ctx, slot, v);
        }
    }
}
