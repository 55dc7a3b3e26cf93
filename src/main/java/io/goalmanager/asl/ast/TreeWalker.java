package io.goalmanager.asl.ast;

/**
 * Visits every statement and expression below a block, depth first, in the order they are
 * written. A subclass overrides the visits of the constructs it cares about and calls
 * {@code super} to go on into their children (or does not, to skip them). The walker itself
 * handles every construct, so a new kind of statement or expression is a compile error here, not a
 * construct the walks silently pass over. Absent parts (an {@code exit} without a status, a
 * {@code try} without {@code finally}) are skipped.
 */
public class TreeWalker implements Stmt.Visitor<Void>, Expr.Visitor<Void> {

    /** Walks the statements of {@code b} (nothing for null). */
    public void walk(Block b) {
        if (b == null) {
            return;
        }
        for (Stmt s : b.statements()) {
            s.accept(this);
        }
    }

    /** Walks {@code e} and what it holds (nothing for null). */
    public void walk(Expr e) {
        if (e != null) {
            e.accept(this);
        }
    }

    // ------------------------------------------------------------------ statements

    @Override
    public Void visitEval(Stmt.Eval s) {
        walk(s.expr());
        return null;
    }

    @Override
    public Void visitAssign(Stmt.Assign s) {
        walk(s.value());
        return null;
    }

    @Override
    public Void visitDeclare(Stmt.Declare s) {
        walk(s.init());
        return null;
    }

    @Override
    public Void visitIf(Stmt.If s) {
        for (Stmt.Branch b : s.branches()) {
            walk(b.condition());
            walk(b.body());
        }
        walk(s.otherwise());
        return null;
    }

    @Override
    public Void visitWhile(Stmt.While s) {
        walk(s.condition());
        walk(s.body());
        return null;
    }

    @Override
    public Void visitFor(Stmt.For s) {
        walk(s.init());
        walk(s.bound());
        walk(s.step());
        walk(s.body());
        return null;
    }

    @Override
    public Void visitForeach(Stmt.Foreach s) {
        walk(s.collection());
        walk(s.body());
        return null;
    }

    @Override
    public Void visitTry(Stmt.Try s) {
        walk(s.body());
        for (Stmt.Catch c : s.catches()) {
            visitCatch(c);
        }
        walk(s.finallyBlock());
        return null;
    }

    /** One catch clause of a {@code try}: its body. */
    public void visitCatch(Stmt.Catch c) {
        walk(c.body());
    }

    @Override
    public Void visitExit(Stmt.Exit s) {
        walk(s.status());
        walk(s.condition());
        return null;
    }

    @Override
    public Void visitReturn(Stmt.Return s) {
        return null;
    }

    // ------------------------------------------------------------------ expressions

    @Override
    public Void visitLiteral(Expr.Literal e) {
        return null;
    }

    @Override
    public Void visitText(Expr.Text e) {
        return null;
    }

    @Override
    public Void visitVar(Expr.Var e) {
        return null;
    }

    @Override
    public Void visitTermValue(Expr.TermValue e) {
        return null;
    }

    @Override
    public Void visitCall(Expr.Call e) {
        walk(e.actor());
        for (Expr a : e.args()) {
            walk(a);
        }
        return null;
    }

    @Override
    public Void visitAsync(Expr.Async e) {
        walk(e.body());
        return null;
    }

    @Override
    public Void visitJoin(Expr.Join e) {
        walk(e.id());
        walk(e.timeout());
        return null;
    }

    @Override
    public Void visitNot(Expr.Not e) {
        walk(e.operand());
        return null;
    }

    @Override
    public Void visitAnd(Expr.And e) {
        for (Expr o : e.operands()) {
            walk(o);
        }
        return null;
    }

    @Override
    public Void visitOr(Expr.Or e) {
        for (Expr o : e.operands()) {
            walk(o);
        }
        return null;
    }
}
