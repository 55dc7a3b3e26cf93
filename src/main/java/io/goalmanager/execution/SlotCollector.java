package io.goalmanager.execution;

import io.goalmanager.asl.ast.Expr;
import io.goalmanager.asl.ast.Stmt;
import io.goalmanager.asl.ast.TreeWalker;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;

/**
 * Gives a slot to every variable of a script before anything is compiled: declared and assigned
 * ones, loop and catch variables, variables read, inside predicates, and naming a whole predicate
 * ({@code goal:!state}).
 */
final class SlotCollector extends TreeWalker {
    private final SlotTable slots;

    SlotCollector(SlotTable slots) {
        this.slots = slots;
    }

    /** The {@code ?x} and {@code !x} variables of a predicate (Prolog variables get no slot). */
    void term(Term t) {
        for (Variable v : t.getVariables()) {
            if (SlotTable.isVariableName(v.getName())) {
                slots.slot(v.getName());
            }
        }
    }

    @Override
    public Void visitAssign(Stmt.Assign s) {
        for (String t : s.targets()) {
            slots.slot(t);
        }
        return super.visitAssign(s);
    }

    @Override
    public Void visitDeclare(Stmt.Declare s) {
        slots.slot(s.name(), s.type().type());
        return super.visitDeclare(s);
    }

    @Override
    public Void visitFor(Stmt.For s) {
        slots.slot(s.variable());
        return super.visitFor(s);
    }

    @Override
    public Void visitForeach(Stmt.Foreach s) {
        slots.slot(s.variable());
        return super.visitForeach(s);
    }

    @Override
    public void visitCatch(Stmt.Catch c) {
        if (c.variable() != null) {
            slots.slot(c.variable());
        }
        super.visitCatch(c);
    }

    @Override
    public Void visitVar(Expr.Var e) {
        slots.slot(e.name());
        return null;
    }

    @Override
    public Void visitTermValue(Expr.TermValue e) {
        term(e.term());
        return null;
    }

    @Override
    public Void visitCall(Expr.Call e) {
        if (SlotTable.isVariableName(e.name())) {
            slots.slot(e.name());
        }
        return super.visitCall(e);
    }
}
