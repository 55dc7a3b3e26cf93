package io.goalmanager.execution.nodes.control;

import io.goalmanager.asl.ast.Pos;
import io.goalmanager.execution.ActionContext;
import io.goalmanager.execution.ExprNode;
import io.goalmanager.execution.StmtNode;
import io.goalmanager.execution.Values;
import io.goalmanager.fol.Symbol;
import io.goalmanager.operators.Comparisons;

/** for (!i = init; !i cmp bound; update): the loop variable is an int. */
public final class ForNode extends StmtNode {
    private final int slot;
    private final ExprNode init;
    private final String comparison;
    private final ExprNode bound;
    private final String update;
    private final ExprNode step;
    private final StmtNode body;

    /** {@code init} and {@code step} may be null; {@code comparison} and {@code update} as in {@code Stmt.For}. */
    public ForNode(int slot, ExprNode init, String comparison, ExprNode bound, String update, ExprNode step,
                   StmtNode body, Pos pos) {
        super(pos);
        this.slot = slot;
        this.init = init;
        this.comparison = comparison;
        this.bound = bound;
        this.update = update;
        this.step = step;
        this.body = body;
    }

    @Override
    public void exec(ActionContext ctx) {
        Object[] s = slots(ctx);
        if (init != null) {
            s[slot] = asInt(single(init.eval(ctx)));
        }
        while (true) {
            checkpoint(ctx);
            if (!compare(s[slot], single(bound.eval(ctx)))) {
                return;
            }
            body.exec(ctx);
            int i = asInt(s[slot]);
            switch (update) {
                case "++":
                    s[slot] = i + 1;
                    break;
                case "--":
                    s[slot] = i - 1;
                    break;
                case "+=":
                    s[slot] = i + asInt(single(step.eval(ctx)));
                    break;
                case "-=":
                    s[slot] = i - asInt(single(step.eval(ctx)));
                    break;
                case "*=":
                    s[slot] = i * asInt(single(step.eval(ctx)));
                    break;
                case "/=": {
                    int d = asInt(single(step.eval(ctx)));
                    if (d == 0) {
                        throw failure("divisionByZero", new Symbol(slotName(ctx, slot)));
                    }
                    s[slot] = i / d;
                    break;
                }
                default:
                    s[slot] = asInt(single(step.eval(ctx)));
            }
        }
    }

    private boolean compare(Object a, Object b) {
        switch (comparison) {
            case "==":
                return Comparisons.same(a, b);
            case "!=":
                return !Comparisons.same(a, b);
            default:
                int c = Comparisons.compare(a, b);
                switch (comparison) {
                    case "lt":
                        return c < 0;
                    case "le":
                        return c <= 0;
                    case "gt":
                        return c > 0;
                    default:
                        return c >= 0;
                }
        }
    }

    private static int asInt(Object v) {
        if (v instanceof Integer) {
            return (Integer) v;
        }
        try {
            return (Integer) Values.convert(v, int.class);
        } catch (ClassCastException e) {
            throw failure("notANumber", Values.toSymbol(v));
        }
    }
}
