package io.goalmanager.execution.nodes.call;

import io.goalmanager.db.ActionDatabase;
import io.goalmanager.db.ActionEntry;
import io.goalmanager.execution.ActionContext;
import io.goalmanager.execution.ExprNode;
import io.goalmanager.fol.Symbol;

/** {@code [actor.]act:name(args)}: resolved by name and number of arguments, agent-specific first. */
public final class ActCallNode extends NamedCallNode<ActionEntry> {

    /** {@code actor} null: the running action's actor. */
    public ActCallNode(String name, ExprNode actor, ExprNode[] args) {
        super(name, actor, args);
    }

    @Override
    ActionEntry find(ActionDatabase db, Symbol who, int arity) {
        return db.lookup(name, arity, who.getName());
    }

    @Override
    Object call(ActionContext ctx, ActionEntry entry, Object[] args, Symbol who) {
        return invoke(ctx, entry, args, who);
    }
}
