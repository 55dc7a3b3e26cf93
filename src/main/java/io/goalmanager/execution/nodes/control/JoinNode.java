package io.goalmanager.execution.nodes.control;

import io.goalmanager.execution.ActionContext;
import io.goalmanager.execution.ExprNode;
import io.goalmanager.execution.Values;

/** {@code join(id[, ms])}: the async block's final status, PROGRESS when the wait timed out. */
public final class JoinNode extends ExprNode {
    private final ExprNode id;
    private final ExprNode timeout;

    /** {@code timeout} null: wait as long as it takes. */
    public JoinNode(ExprNode id, ExprNode timeout) {
        this.id = id;
        this.timeout = timeout;
    }

    @Override
    public Object eval(ActionContext ctx) {
        Object v = single(id.eval(ctx));
        long ms = -1;
        if (timeout != null) {
            Object t = single(timeout.eval(ctx));
            ms = ((Number) Values.convert(t, long.class)).longValue();
        }
        long key;
        try {
            key = ((Number) Values.convert(v, long.class)).longValue();
        } catch (ClassCastException e) {
            throw failure("notAnAsyncId", Values.toSymbol(v));
        }
        return join(ctx, key, ms);
    }
}
