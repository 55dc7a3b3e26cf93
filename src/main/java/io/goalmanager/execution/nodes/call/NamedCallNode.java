package io.goalmanager.execution.nodes.call;

import io.goalmanager.db.ActionDatabase;
import io.goalmanager.db.ActionEntry;
import io.goalmanager.execution.ActionContext;
import io.goalmanager.execution.ExprNode;
import io.goalmanager.fol.Symbol;

/**
 * A call {@code [actor.]kind:name(args)} of an entry found by name, actor and number of arguments
 * ({@code act:}, {@code tsc:}): evaluates the arguments and the actor, finds the entry (the call
 * site keeps its last lookup until the database changes) and calls it.
 *
 * @param <E> the kind of entry the call reaches
 */
abstract class NamedCallNode<E extends ActionEntry> extends CallNode {
    final String name;
    private final ExprNode actor;
    private final ExprNode[] args;
    private volatile CachedLookup cached;

    /** {@code actor} null: the running action's actor. */
    NamedCallNode(String name, ExprNode actor, ExprNode[] args) {
        this.name = name;
        this.actor = actor;
        this.args = args;
    }

    @Override
    public final Object eval(ActionContext ctx) {
        Object[] a = evalArgs(args, ctx);
        Symbol who = actorOf(actor, ctx);
        E e = lookup(ctx, who, a.length);
        if (e == null) {
            throw notFound(name);
        }
        return call(ctx, e, a, who);
    }

    /** The entry this call reaches for the actor and number of arguments; null when there is none. */
    abstract E find(ActionDatabase db, Symbol who, int arity);

    /** Calls the entry found with the evaluated arguments. */
    abstract Object call(ActionContext ctx, E entry, Object[] args, Symbol who);

    @SuppressWarnings("unchecked") // only find's results are cached
    private E lookup(ActionContext ctx, Symbol who, int arity) {
        ActionDatabase db = database(ctx);
        long v = db.getVersion();
        CachedLookup c = cached;
        if (c != null && c.holdsFor(v, who, arity)) {
            return (E) c.entry;
        }
        E e = find(db, who, arity);
        cached = new CachedLookup(v, who, arity, e);
        return e;
    }
}
