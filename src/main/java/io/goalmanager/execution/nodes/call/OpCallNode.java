package io.goalmanager.execution.nodes.call;

import io.goalmanager.db.Operator;
import io.goalmanager.execution.ActionContext;
import io.goalmanager.execution.ActionFailure;
import io.goalmanager.execution.ExprNode;
import io.goalmanager.execution.Values;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;
import io.goalmanager.goal.ActionStatus;
import io.goalmanager.operators.Overloads;

import java.util.List;

/** {@code op:name(args)}: overload chosen by the runtime classes of the arguments, cached here. */
public final class OpCallNode extends CallNode {
    private final String name;
    private final ExprNode[] args;
    private final List<Operator> overloads;
    private Class<?>[] cachedClasses;
    private Operator cached;

    public OpCallNode(String name, ExprNode[] args, List<Operator> overloads) {
        this.name = name;
        this.args = args;
        this.overloads = overloads;
    }

    @Override
    public Object eval(ActionContext ctx) {
        Object[] a = evalArgs(args, ctx);
        Operator op = resolve(a);
        if (op == null) {
            Object[] plain = plainValues(a);
            op = plain == null ? null
                    : Overloads.select(overloads, Operator::getParameterTypes, Operator::isVarargs, plain);
            if (op == null) {
                if (overloads.isEmpty()) {
                    throw notFound("op:" + name);
                }
                throw new ActionFailure(ActionStatus.FAIL, new Predicate("noOverload",
                        new Symbol("op:" + name), new Symbol(describe(a))));
            }
            a = plain;
        }
        try {
            Object r = op.getFunction().apply(ctx, Overloads.arrange(op.getParameterTypes(), op.isVarargs(), a));
            return op.returnsValue() ? r : null;
        } catch (Exception e) {
            if (isSignal(e)) {
                throw (RuntimeException) e;
            }
            throw failure(e);
        }
    }

    private Operator resolve(Object[] a) {
        Class<?>[] k = cachedClasses;
        if (k != null && k.length == a.length) {
            boolean same = true;
            for (int i = 0; i < a.length; i++) {
                if (a[i] == null || a[i].getClass() != k[i]) {
                    same = false;
                    break;
                }
            }
            if (same) {
                return cached;
            }
        }
        Operator op = Overloads.select(overloads, Operator::getParameterTypes, Operator::isVarargs, a);
        if (op != null) {
            Class<?>[] classes = new Class<?>[a.length];
            boolean cacheable = true;
            for (int i = 0; i < a.length; i++) {
                if (a[i] == null) {
                    cacheable = false;
                    break;
                }
                classes[i] = a[i].getClass();
            }
            if (cacheable) {
                cached = op;
                cachedClasses = classes;
            }
        }
        return op;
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
