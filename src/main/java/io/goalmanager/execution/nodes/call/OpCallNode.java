package io.goalmanager.execution.nodes.call;

import io.goalmanager.action.ActionStatus;
import io.goalmanager.action.Values;
import io.goalmanager.db.Operator;
import io.goalmanager.execution.ActionContext;
import io.goalmanager.execution.ActionFailure;
import io.goalmanager.execution.ExprNode;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;
import io.goalmanager.operators.BinaryFunction;
import io.goalmanager.operators.Overloads;

import java.util.List;

/**
 * {@code op:name(args)}: overload chosen by the runtime classes of the arguments, cached here. A
 * call with two arguments whose operator takes them one by one ({@link BinaryFunction}, as the
 * arithmetic and comparisons do) builds no argument array.
 */
public final class OpCallNode extends CallNode {
    private final String name;
    private final ExprNode[] args;
    // the two arguments of a two-argument call as fields (null otherwise): read on every call
    private final ExprNode first;
    private final ExprNode second;
    private final List<Operator> overloads;
    private ResolvedOp resolved;

    public OpCallNode(String name, ExprNode[] args, List<Operator> overloads) {
        this.name = name;
        this.args = args;
        this.first = args.length == 2 ? args[0] : null;
        this.second = args.length == 2 ? args[1] : null;
        this.overloads = overloads;
    }

    @Override
    public Object eval(ActionContext ctx) {
        if (first != null) {
            Object a = single(first.eval(ctx));
            Object b = single(second.eval(ctx));
            ResolvedOp r = resolved;
            if (r != null && r.binary != null && r.holdsFor(a, b)) {
                return callBinary(r, ctx, a, b);
            }
            return call(ctx, new Object[] {a, b});
        }
        return call(ctx, evalArgs(args, ctx));
    }

    private static Object callBinary(ResolvedOp r, ActionContext ctx, Object a, Object b) {
        try {
            Object v = r.binary.apply(ctx, a, b);
            return r.returnsValue ? v : null;
        } catch (Exception e) {
            throw rethrown(e);
        }
    }

    private Object call(ActionContext ctx, Object[] a) {
        ResolvedOp r = resolve(a);
        if (r != null) {
            return apply(ctx, r.function, r.returnsValue, Overloads.arrange(r.params, r.varargs, a));
        }
        Object[] plain = plainValues(a);
        Operator op = plain == null ? null
                : Overloads.select(overloads, Operator::getParameterTypes, Operator::isVarargs, plain);
        if (op == null) {
            if (overloads.isEmpty()) {
                throw notFound("op:" + name);
            }
            throw new ActionFailure(ActionStatus.FAIL, new Predicate("noOverload",
                    new Symbol("op:" + name), new Symbol(describe(a))));
        }
        return apply(ctx, op.getFunction(), op.returnsValue(),
                Overloads.arrange(op.getParameterTypes(), op.isVarargs(), plain));
    }

    private static Object apply(ActionContext ctx, Operator.Function f, boolean returnsValue, Object[] args) {
        try {
            Object v = f.apply(ctx, args);
            return returnsValue ? v : null;
        } catch (Exception e) {
            throw rethrown(e);
        }
    }

    private static RuntimeException rethrown(Exception e) {
        return isSignal(e) ? (RuntimeException) e : failure(e);
    }

    /** The overload for the arguments' classes, from the cache when they are the last ones seen; null when none applies. */
    private ResolvedOp resolve(Object[] a) {
        ResolvedOp r = resolved;
        if (r != null && r.holdsFor(a)) {
            return r;
        }
        Operator op = Overloads.select(overloads, Operator::getParameterTypes, Operator::isVarargs, a);
        if (op == null) {
            return null;
        }
        Class<?>[] classes = new Class<?>[a.length];
        boolean cacheable = true;
        for (int i = 0; i < a.length; i++) {
            if (a[i] == null) {
                cacheable = false; // a null fits many parameter types: resolve it again next time
                break;
            }
            classes[i] = a[i].getClass();
        }
        r = new ResolvedOp(classes, op);
        if (cacheable) {
            resolved = r;
        }
        return r;
    }

    /** Symbols as the Java values they name (numbers, strings), to retry overload resolution. */
    private static Object[] plainValues(Object[] a) {
        Object[] out = a.clone();
        boolean changed = false;
        for (int i = 0; i < a.length; i++) {
            if (a[i] instanceof Symbol && !(a[i] instanceof Term) && !(a[i] instanceof Variable)) {
                Symbol s = (Symbol) a[i];
                out[i] = s.isNumber() ? number(s.getName()) : Values.print(s);
                changed = true;
            } else if (a[i] instanceof String && isNumeric((String) a[i])) {
                out[i] = number((String) a[i]);
                changed = true;
            }
        }
        return changed ? out : null;
    }

    private static boolean isNumeric(String s) {
        return new Symbol(s).isNumber();
    }

    private static Object number(String s) {
        try {
            return Integer.parseInt(s);
        } catch (NumberFormatException e) {
            try {
                return Long.parseLong(s);
            } catch (NumberFormatException e2) {
                return Double.parseDouble(s);
            }
        }
    }

    private static String describe(Object[] a) {
        StringBuilder sb = new StringBuilder();
        for (int i = 0; i < a.length; i++) {
            if (i > 0) {
                sb.append(',');
            }
            sb.append(a[i] == null ? "null" : a[i].getClass().getSimpleName());
        }
        return sb.toString();
    }
}
