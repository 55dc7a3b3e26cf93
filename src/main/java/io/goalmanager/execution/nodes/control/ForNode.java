package io.goalmanager.execution.nodes.control;

import io.goalmanager.action.Values;
import io.goalmanager.asl.ast.Pos;
import io.goalmanager.execution.ActionContext;
import io.goalmanager.execution.ExprNode;
import io.goalmanager.execution.StmtNode;
import io.goalmanager.fol.Symbol;
import io.goalmanager.operators.Comparisons;

/** for (!i = init; !i cmp bound; update): the loop variable is an int. */
public final class ForNode extends StmtNode {
    private final int slot;
    private final ExprNode init;
    // the comparison and update as small codes, not strings: a string switch hashes every iteration
    private static final int EQ = 0, NE = 1, LT = 2, LE = 3, GT = 4, GE = 5;
    private static final int INC = 0, DEC = 1, ADD = 2, SUB = 3, MUL = 4, DIV = 5, SET = 6;
    private final int comparison;
    private final ExprNode bound;
    private final int update;
    private final ExprNode step;
    private final StmtNode body;
    // the body's statements when it is a block, run here rather than through the block's exec: the
    // JIT then compiles a whole iteration as one piece (a block's own compiled code is too big to inline)
    private final StmtNode[] statements;

    /** {@code init} and {@code step} may be null; {@code comparison} and {@code update} as in {@code Stmt.For}. */
    public ForNode(int slot, ExprNode init, String comparison, ExprNode bound, String update, ExprNode step,
                   StmtNode body, Pos pos) {
        super(pos);
        this.slot = slot;
        this.init = init;
        this.comparison = comparisonCode(comparison);
        this.bound = bound;
        this.update = updateCode(update);
        this.step = step;
        this.body = body;
        this.statements = BlockNode.statementsOf(body);
    }

    @Override
    public void exec(ActionContext ctx) {
        Object[] s = slots(ctx);
        if (init != null) {
            s[slot] = asInt(single(init.eval(ctx)));
        }
        while (true) {
            // each statement of the body passes the checkpoint before it runs (as in a block), so the
            // loop's own is only for a body without statements of its own: one per iteration, not two
            if (statements == null || statements.length == 0) {
                checkpoint(ctx);
            }
            if (!compare(s[slot], single(bound.eval(ctx)))) {
                return;
            }
            if (statements == null) {
                body.exec(ctx);
            } else if (statements.length == 1) {
                checkpoint(ctx);
                try {
                    statements[0].exec(ctx);
                } catch (RuntimeException e) {
                    throw isSignal(e) ? e : failure(e); // as the block does
                }
            } else {
                for (StmtNode st : statements) {
                    checkpoint(ctx);
                    try {
                        st.exec(ctx);
                    } catch (RuntimeException e) {
                        throw isSignal(e) ? e : failure(e);
                    }
                }
            }
            int i = asInt(s[slot]);
            s[slot] = update == INC ? i + 1 : update == DEC ? i - 1 : next(ctx, i);
        }
    }

    /** The loop variable's next value for the updates with a step ({@code +=}, ..., {@code =}). */
    private int next(ActionContext ctx, int i) {
        int v = asInt(single(step.eval(ctx)));
        switch (update) {
            case ADD:
                return i + v;
            case SUB:
                return i - v;
            case MUL:
                return i * v;
            case DIV:
                if (v == 0) {
                    throw failure("divisionByZero", new Symbol(slotName(ctx, slot)));
                }
                return i / v;
            default:
                return v;
        }
    }

    private static int comparisonCode(String c) {
        switch (c) {
            case "==":
                return EQ;
            case "!=":
                return NE;
            case "lt":
                return LT;
            case "le":
                return LE;
            case "gt":
                return GT;
            default:
                return GE;
        }
    }

    private static int updateCode(String u) {
        switch (u) {
            case "++":
                return INC;
            case "--":
                return DEC;
            case "+=":
                return ADD;
            case "-=":
                return SUB;
            case "*=":
                return MUL;
            case "/=":
                return DIV;
            default:
                return SET;
        }
    }

    private boolean compare(Object a, Object b) {
        if (a instanceof Integer && b instanceof Integer) {
            // what the general comparison gives for two ints (they compare exactly as doubles), without it
            int c = Integer.compare((Integer) a, (Integer) b);
            return test(c);
        }
        return compareValues(a, b);
    }

    private boolean test(int c) {
        switch (comparison) {
            case EQ:
                return c == 0;
            case NE:
                return c != 0;
            case LT:
                return c < 0;
            case LE:
                return c <= 0;
            case GT:
                return c > 0;
            default:
                return c >= 0;
        }
    }

    private boolean compareValues(Object a, Object b) {
        switch (comparison) {
            case EQ:
                return Comparisons.same(a, b);
            case NE:
                return !Comparisons.same(a, b);
            default:
                return test(Comparisons.compare(a, b));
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
