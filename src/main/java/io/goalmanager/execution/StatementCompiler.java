package io.goalmanager.execution;

import io.goalmanager.action.ActionStatus;
import io.goalmanager.action.Values;
import io.goalmanager.asl.ast.Block;
import io.goalmanager.asl.ast.Expr;
import io.goalmanager.asl.ast.Pos;
import io.goalmanager.asl.ast.Stmt;
import io.goalmanager.db.OperatorDatabase;
import io.goalmanager.execution.nodes.control.BlockNode;
import io.goalmanager.execution.nodes.control.CatchNode;
import io.goalmanager.execution.nodes.control.ExitNode;
import io.goalmanager.execution.nodes.control.ForNode;
import io.goalmanager.execution.nodes.control.ForeachNode;
import io.goalmanager.execution.nodes.control.IfNode;
import io.goalmanager.execution.nodes.control.ReturnNode;
import io.goalmanager.execution.nodes.control.TryNode;
import io.goalmanager.execution.nodes.control.WhileNode;
import io.goalmanager.execution.nodes.statement.AssignManyNode;
import io.goalmanager.execution.nodes.statement.AssignNode;
import io.goalmanager.execution.nodes.statement.EvalNode;
import io.goalmanager.execution.nodes.statement.NopNode;
import io.goalmanager.execution.nodes.value.ConstNode;
import io.goalmanager.fol.Symbol;

/** Compiles statements to statement nodes; every variable already has its slot ({@link SlotCollector}). */
final class StatementCompiler implements Stmt.Visitor<StmtNode> {
    private final SlotTable slots;
    private final ExpressionCompiler exprs;

    StatementCompiler(SlotTable slots, OperatorDatabase ops) {
        this.slots = slots;
        this.exprs = new ExpressionCompiler(slots, ops, this);
    }

    ExpressionCompiler expressions() {
        return exprs;
    }

    /** A block; its statements run one after the other, each after the checkpoint. */
    StmtNode block(Block b, Pos pos) {
        StmtNode[] out = new StmtNode[b.statements().size()];
        for (int i = 0; i < out.length; i++) {
            out[i] = b.statements().get(i).accept(this);
        }
        return new BlockNode(out, pos);
    }

    private ExprNode expr(Expr e) {
        return exprs.compile(e);
    }

    private ExprNode exprOrNull(Expr e) {
        return e == null ? null : exprs.compile(e);
    }

    @Override
    public StmtNode visitEval(Stmt.Eval s) {
        return new EvalNode(expr(s.expr()), s.pos());
    }

    @Override
    public StmtNode visitAssign(Stmt.Assign a) {
        if (a.targets().size() == 1) {
            return assign(slots.get(a.targets().get(0)), a.value(), a.pos());
        }
        int[] ts = new int[a.targets().size()];
        for (int i = 0; i < ts.length; i++) {
            ts[i] = slots.get(a.targets().get(i));
        }
        return new AssignManyNode(ts, expr(a.value()), a.pos());
    }

    @Override
    public StmtNode visitDeclare(Stmt.Declare d) {
        return d.init() == null ? new NopNode(d.pos()) : assign(slots.get(d.name()), d.init(), d.pos());
    }

    /** {@code !x = value}: the slot's declared type is known here, so the node checks it without a lookup. */
    private StmtNode assign(int slot, Expr value, Pos pos) {
        return new AssignNode(slot, Values.boxed(slots.type(slot)), expr(value), pos);
    }

    @Override
    public StmtNode visitIf(Stmt.If i) {
        Pos p = i.pos();
        ExprNode[] conds = new ExprNode[i.branches().size()];
        StmtNode[] bodies = new StmtNode[conds.length];
        for (int k = 0; k < conds.length; k++) {
            conds[k] = expr(i.branches().get(k).condition());
            bodies[k] = block(i.branches().get(k).body(), p);
        }
        StmtNode otherwise = i.otherwise().isEmpty() ? null : block(i.otherwise(), p);
        return new IfNode(conds, bodies, otherwise, p);
    }

    @Override
    public StmtNode visitWhile(Stmt.While w) {
        return new WhileNode(expr(w.condition()), block(w.body(), w.pos()), w.doWhile(), w.pos());
    }

    @Override
    public StmtNode visitFor(Stmt.For f) {
        Pos p = f.pos();
        return new ForNode(slots.get(f.variable()), exprOrNull(f.init()), f.comparison(), expr(f.bound()), f.update(),
                exprOrNull(f.step()), block(f.body(), p), p);
    }

    @Override
    public StmtNode visitForeach(Stmt.Foreach f) {
        return new ForeachNode(slots.get(f.variable()), expr(f.collection()), block(f.body(), f.pos()), f.pos());
    }

    @Override
    public StmtNode visitTry(Stmt.Try t) {
        Pos p = t.pos();
        CatchNode[] cs = new CatchNode[t.catches().size()];
        for (int i = 0; i < cs.length; i++) {
            Stmt.Catch c = t.catches().get(i);
            cs[i] = new CatchNode(c.status() == null ? null : ActionStatus.byName(c.status()),
                    c.variable() == null ? -1 : slots.get(c.variable()), block(c.body(), c.pos()));
        }
        return new TryNode(block(t.body(), p), cs, t.finallyBlock() == null ? null : block(t.finallyBlock(), p), p);
    }

    @Override
    public StmtNode visitExit(Stmt.Exit x) {
        ExprNode status = null;
        if (x.status() instanceof Expr.Literal && ((Expr.Literal) x.status()).value() instanceof Symbol) {
            // a status written as a name is looked up once, here
            String name = ((Symbol) ((Expr.Literal) x.status()).value()).getName();
            ActionStatus st = ActionStatus.byName(name);
            status = new ConstNode(st != null ? st : name);
        } else if (x.status() != null) {
            status = expr(x.status());
        }
        return new ExitNode(status, exprOrNull(x.condition()), x.pos());
    }

    @Override
    public StmtNode visitReturn(Stmt.Return r) {
        return new ReturnNode(r.pos());
    }
}
