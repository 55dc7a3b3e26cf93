package io.goalmanager.execution;

import io.goalmanager.asl.ast.CallKind;
import io.goalmanager.asl.ast.Expr;
import io.goalmanager.db.OperatorDatabase;
import io.goalmanager.execution.nodes.call.ActCallNode;
import io.goalmanager.execution.nodes.call.GoalCallNode;
import io.goalmanager.execution.nodes.call.ObsCallNode;
import io.goalmanager.execution.nodes.call.OpCallNode;
import io.goalmanager.execution.nodes.call.TscCallNode;
import io.goalmanager.execution.nodes.control.AsyncNode;
import io.goalmanager.execution.nodes.control.JoinNode;
import io.goalmanager.execution.nodes.value.AndNode;
import io.goalmanager.execution.nodes.value.ConstNode;
import io.goalmanager.execution.nodes.value.NotNode;
import io.goalmanager.execution.nodes.value.OrNode;
import io.goalmanager.execution.nodes.value.TermValueNode;
import io.goalmanager.execution.nodes.value.TextNode;
import io.goalmanager.execution.nodes.value.VarNode;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Variable;

import java.util.ArrayList;
import java.util.List;

/**
 * Compiles expressions to expression nodes: variables become slot reads, predicate values
 * templates, string literals text and slots, calls call nodes with their operator overloads
 * looked up.
 */
final class ExpressionCompiler implements Expr.Visitor<ExprNode> {
    private final SlotTable slots;
    private final OperatorDatabase ops;
    private final StatementCompiler statements;

    ExpressionCompiler(SlotTable slots, OperatorDatabase ops, StatementCompiler statements) {
        this.slots = slots;
        this.ops = ops;
        this.statements = statements;
    }

    ExprNode compile(Expr e) {
        return e.accept(this);
    }

    private ExprNode[] compileAll(List<Expr> list) {
        ExprNode[] out = new ExprNode[list.size()];
        for (int i = 0; i < out.length; i++) {
            out[i] = compile(list.get(i));
        }
        return out;
    }

    @Override
    public ExprNode visitLiteral(Expr.Literal e) {
        return new ConstNode(e.value());
    }

    @Override
    public ExprNode visitText(Expr.Text e) {
        return text(e.raw());
    }

    @Override
    public ExprNode visitVar(Expr.Var e) {
        return new VarNode(slots.get(e.name()));
    }

    @Override
    public ExprNode visitTermValue(Expr.TermValue e) {
        return new TermValueNode(new Template(Predicate.of(e.term()), slots.index()));
    }

    @Override
    public ExprNode visitAsync(Expr.Async e) {
        return new AsyncNode(statements.block(e.body(), e.pos()));
    }

    @Override
    public ExprNode visitJoin(Expr.Join j) {
        return new JoinNode(compile(j.id()), j.timeout() == null ? null : compile(j.timeout()));
    }

    @Override
    public ExprNode visitNot(Expr.Not e) {
        return new NotNode(compile(e.operand()));
    }

    @Override
    public ExprNode visitAnd(Expr.And e) {
        return new AndNode(compileAll(e.operands()));
    }

    @Override
    public ExprNode visitOr(Expr.Or e) {
        return new OrNode(compileAll(e.operands()));
    }

    @Override
    public ExprNode visitCall(Expr.Call c) {
        ExprNode actor = c.actor() == null ? null : compile(c.actor());
        ExprNode[] args = compileAll(c.args());
        switch (c.kind()) {
            case OP:
                return new OpCallNode(c.name(), args, ops.get(c.name()));
            case ACT:
                return new ActCallNode(c.name(), actor, args);
            case TSC:
                return new TscCallNode(c.name(), actor, args);
            case GOAL:
            case OBS:
                return predicateCall(c, actor, args);
            default:
                throw new IllegalStateException("no call node for the call kind " + c.kind());
        }
    }

    /** {@code goal:} and {@code obs:}: the arguments are predicate arguments, variables among them free when unbound. */
    private ExprNode predicateCall(Expr.Call c, ExprNode actor, ExprNode[] args) {
        String[] varNames = new String[args.length];
        Symbol[] syms = new Symbol[args.length];
        for (int i = 0; i < args.length; i++) {
            Expr a = c.args().get(i);
            if (a instanceof Expr.Var) {
                varNames[i] = ((Expr.Var) a).name();
                syms[i] = new Variable(varNames[i]);
            } else {
                syms[i] = new Symbol("_");
            }
        }
        int nameSlot = SlotTable.isVariableName(c.name()) ? slots.get(c.name()) : -1;
        if (c.kind() == CallKind.GOAL) {
            return new GoalCallNode(c.name(), nameSlot, actor, args, varNames);
        }
        String functor = nameSlot >= 0 ? "_" : c.name();
        return new ObsCallNode(c.name(), nameSlot, actor, args, varNames,
                new Template(new Predicate(functor, syms), slots.index()));
    }

    /** Splits a string literal into text and the variables to interpolate ({@code \?x} stays literal). */
    private ExprNode text(String raw) {
        List<String> literals = new ArrayList<>();
        List<Integer> vars = new ArrayList<>();
        List<String> names = new ArrayList<>();
        StringBuilder sb = new StringBuilder();
        int n = raw.length();
        for (int i = 0; i < n; i++) {
            char c = raw.charAt(i);
            if (c == '\\' && i + 1 < n) {
                char x = raw.charAt(++i);
                sb.append(x == 'n' ? '\n' : x == 't' ? '\t' : x == 'r' ? '\r' : x);
                continue;
            }
            if ((c == '?' || c == '!') && i + 1 < n && isNameStart(raw.charAt(i + 1))) {
                int j = i + 1;
                while (j < n && isNamePart(raw.charAt(j))) {
                    j++;
                }
                String name = raw.substring(i, j);
                Integer slot = slots.find(name);
                if (slot != null) {
                    literals.add(sb.toString());
                    sb.setLength(0);
                    vars.add(slot);
                    names.add(name);
                    i = j - 1;
                    continue;
                }
            }
            sb.append(c);
        }
        literals.add(sb.toString());
        int[] vs = new int[vars.size()];
        for (int i = 0; i < vs.length; i++) {
            vs[i] = vars.get(i);
        }
        return new TextNode(literals.toArray(new String[0]), vs, names.toArray(new String[0]));
    }

    private static boolean isNameStart(char c) {
        return Character.isLetter(c) || c == '_' || c == '$';
    }

    private static boolean isNamePart(char c) {
        return Character.isLetterOrDigit(c) || c == '_' || c == '$';
    }
}
