package io.goalmanager.execution.nodes.call;

import io.goalmanager.execution.ActionContext;
import io.goalmanager.execution.ExprNode;
import io.goalmanager.execution.Values;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;

/** A call {@code [actor.]kind:name(args)}: what the call nodes share (arguments, actor, goal predicates). */
abstract class CallNode extends ExprNode {

    static Object[] evalArgs(ExprNode[] args, ActionContext ctx) {
        Object[] out = new Object[args.length];
        for (int i = 0; i < args.length; i++) {
            out[i] = single(args[i].eval(ctx));
        }
        return out;
    }

    /** The actor prefix's value; without a prefix, the running action's actor. */
    static Symbol actorOf(ExprNode actor, ActionContext ctx) {
        if (actor == null) {
            return ctx.getActor();
        }
        Object v = single(actor.eval(ctx));
        if (v == null) {
            throw failure("unboundActor");
        }
        return Values.toSymbol(v);
    }

    /** Builds the predicate of a goal: or obs: call; unbound variables stay free. */
    static Predicate predicateOf(String name, int nameSlot, ExprNode[] args, String[] varNames, ActionContext ctx) {
        Symbol[] syms = new Symbol[args.length];
        for (int i = 0; i < args.length; i++) {
            Object v = single(args[i].eval(ctx));
            syms[i] = v == null && varNames[i] != null ? new Variable(varNames[i]) : Values.toSymbol(v);
        }
        if (nameSlot >= 0) {
            // goal:!state: the variable holds the whole predicate (built at run time)
            Object v = slots(ctx)[nameSlot];
            if (v == null) {
                throw failure("unbound", new Symbol(name));
            }
            Symbol p = Values.toSymbol(v);
            if (p instanceof Term && args.length == 0) {
                return Predicate.of((Term) p);
            }
            return new Predicate(p.getName(), syms);
        }
        return new Predicate(name, syms);
    }
}
