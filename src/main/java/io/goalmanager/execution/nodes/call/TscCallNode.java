package io.goalmanager.execution.nodes.call;

import io.goalmanager.db.ActionDatabase;
import io.goalmanager.db.ActionEntry;
import io.goalmanager.db.PrimitiveEntry;
import io.goalmanager.execution.ActionContext;
import io.goalmanager.execution.ExprNode;
import io.goalmanager.fol.Symbol;

/**
 * {@code [actor.]tsc:method(args)}: a primitive called directly, no conditions or effects. The
 * method gets exactly the arguments written ({@code tsc:tsc3(?actor, !arg)} calls
 * {@code tsc3(Symbol actor, Symbol arg)} with both); the actor prefix only chooses whose
 * primitives are looked at: the actor's agent's first, then generic ones.
 */
public final class TscCallNode extends NamedCallNode<PrimitiveEntry> {

    /** {@code actor} null: the running action's actor. */
    public TscCallNode(String name, ExprNode actor, ExprNode[] args) {
        super(name, actor, args);
    }

    @Override
    PrimitiveEntry find(ActionDatabase db, Symbol who, int arity) {
        PrimitiveEntry best = null;
        for (ActionEntry e : db.getEntries(name)) {
            if (!(e instanceof PrimitiveEntry)) {
                continue;
            }
            PrimitiveEntry p = (PrimitiveEntry) e;
            int params = p.getMethod().getParameterCount() - (p.passesContext() ? 1 : 0);
            if (params != arity || (p.getAgent() != null && !p.getAgent().equals(who.getName()))) {
                continue; // another arity, or another agent's primitive
            }
            if (best == null || (best.getAgent() == null && p.getAgent() != null)) {
                best = p; // the agent's own before a generic one; else the first loaded
            }
        }
        return best;
    }

    @Override
    Object call(ActionContext ctx, PrimitiveEntry entry, Object[] args, Symbol who) {
        return callPrimitive(ctx, entry, args, who);
    }
}
