package io.goalmanager.execution.nodes.call;

import io.goalmanager.db.ActionDatabase;
import io.goalmanager.db.ActionEntry;
import io.goalmanager.execution.ActionContext;
import io.goalmanager.execution.ExprNode;
import io.goalmanager.fol.Symbol;

/** {@code [actor.]act:name(args)}: resolved by name and number of arguments, agent-specific first. */
public final class ActCallNode extends CallNode {
    private final String name;
    private final ExprNode actor;
    private final ExprNode[] args;
    private volatile CachedLookup cached;

    /** {@code actor} null: the running action's actor. */
    public ActCallNode(String name, ExprNode actor, ExprNode[] args) {
        this.name = name;
        this.actor = actor;
        this.args = args;
    }

    @Override
    public Object eval(ActionContext ctx) {
        Object[] a = evalArgs(args, ctx);
        Symbol who = actorOf(actor, ctx);
        ActionEntry e = lookup(ctx, who, a.length);
        if (e == null) {
            throw notFound(name);
        }
        return invoke(ctx, e, a, who);
    }

    private ActionEntry lookup(ActionContext ctx, Symbol who, int arity) {
        ActionDatabase db = database(ctx);
        long v = db.getVersion();
        CachedLookup c = cached;
        if (c != null && c.holdsFor(v, who, arity)) {
            return c.entry;
        }
        ActionEntry e = db.lookup(name, arity, who.getName());
        cached = new CachedLookup(v, who, arity, e);
        return e;
    }
}
