package io.goalmanager.asl;

import io.goalmanager.asl.ASLParser.AssignStmtContext;
import io.goalmanager.asl.ASLParser.AsyncStmtContext;
import io.goalmanager.asl.ASLParser.BlockContext;
import io.goalmanager.asl.ASLParser.CallStmtContext;
import io.goalmanager.asl.ASLParser.CatchClauseContext;
import io.goalmanager.asl.ASLParser.DeclStmtContext;
import io.goalmanager.asl.ASLParser.DeclarationContext;
import io.goalmanager.asl.ASLParser.DoWhileStmtContext;
import io.goalmanager.asl.ASLParser.ExitStmtContext;
import io.goalmanager.asl.ASLParser.ForCondContext;
import io.goalmanager.asl.ASLParser.ForStmtContext;
import io.goalmanager.asl.ASLParser.ForUpdateContext;
import io.goalmanager.asl.ASLParser.ForeachStmtContext;
import io.goalmanager.asl.ASLParser.IfStmtContext;
import io.goalmanager.asl.ASLParser.ItemContext;
import io.goalmanager.asl.ASLParser.JoinStmtContext;
import io.goalmanager.asl.ASLParser.NameValueContext;
import io.goalmanager.asl.ASLParser.ReturnStmtContext;
import io.goalmanager.asl.ASLParser.StatementContext;
import io.goalmanager.asl.ASLParser.TargetsContext;
import io.goalmanager.asl.ASLParser.TryStmtContext;
import io.goalmanager.asl.ASLParser.ValueContext;
import io.goalmanager.asl.ASLParser.VarValueContext;
import io.goalmanager.asl.ASLParser.VariableContext;
import io.goalmanager.asl.ASLParser.WhileStmtContext;
import io.goalmanager.asl.ast.Block;
import io.goalmanager.asl.ast.Expr;
import io.goalmanager.asl.ast.Pos;
import io.goalmanager.asl.ast.Stmt;
import io.goalmanager.asl.ast.TypeRef;
import io.goalmanager.fol.Symbol;
import io.goalmanager.goal.ActionStatus;
import org.antlr.v4.runtime.tree.RuleNode;

import java.util.ArrayList;
import java.util.List;

import static io.goalmanager.asl.LoadContext.varName;
import static io.goalmanager.asl.Suggestions.didYouMean;

/**
 * Builds statements from the parse tree: one visit per alternative of the grammar's
 * {@code statement}. Records the variables each statement defines.
 */
final class StatementBuilder extends ASLBaseVisitor<Stmt> {
    private static final List<String> STATUS_NAMES =
            java.util.Arrays.stream(ActionStatus.values()).map(Enum::name).toList();

    private final LoadContext ctx;
    private final TypeBuilder types;
    private final ExpressionBuilder exprs;

    StatementBuilder(LoadContext ctx, TypeBuilder types, ExpressionBuilder exprs) {
        this.ctx = ctx;
        this.types = types;
        this.exprs = exprs;
    }

    /** A statement, or null when it is reported and left out. */
    Stmt statement(StatementContext s) {
        return s.accept(this);
    }

    Block block(BlockContext b) {
        List<Stmt> out = new ArrayList<>();
        for (ItemContext item : b.item()) {
            if (item.statement() == null) {
                ctx.error(item, misplaced(item) + " is only allowed at the top level of an action, not inside a block");
                continue;
            }
            Stmt s = statement(item.statement());
            if (s != null) {
                out.add(s);
            }
        }
        return new Block(out);
    }

    private static String misplaced(ItemContext item) {
        if (item.setting() != null) {
            return "the setting " + item.setting().ident().getText();
        }
        if (item.conditionsBlock() != null) {
            return "conditions";
        }
        if (item.effectsBlock() != null) {
            return "effects";
        }
        if (item.locksDecl() != null) {
            return "locks";
        }
        if (item.observesDecl() != null) {
            return "observes";
        }
        if (item.interruptsBlock() != null) {
            return "onInterrupt";
        }
        if (item.recoveryBlock() != null) {
            return "recovery";
        }
        throw new IllegalStateException("no statement builder for the item " + item.getText());
    }

    /**
     * A statement the parser left without an alternative (after a repaired syntax problem) is
     * reported; a grammar alternative this builder has no visit for is a bug, and fails at once.
     */
    @Override
    public Stmt visitChildren(RuleNode node) {
        if (node.getClass() == StatementContext.class) {
            ctx.error((StatementContext) node, "statement not understood");
            return null;
        }
        throw new IllegalStateException("no statement builder for " + node.getClass().getSimpleName()
                + " '" + node.getText() + "'");
    }

    @Override
    public Stmt visitDeclStmt(DeclStmtContext c) {
        DeclarationContext d = c.declaration();
        TypeRef type = types.type(d.javaType());
        String name = varName(d.variable());
        ctx.define(name);
        Expr init = null;
        if (d.ASYNC() != null) {
            init = new Expr.Async(block(d.block()), ctx.pos(d.ASYNC().getSymbol()));
        } else if (d.join() != null) {
            init = exprs.join(d.join());
        } else if (d.call() != null) {
            init = exprs.call(d.call());
        } else if (d.value() != null) {
            init = exprs.value(d.value());
        }
        return type == null ? null : new Stmt.Declare(type, name, init, ctx.pos(c));
    }

    @Override
    public Stmt visitIfStmt(IfStmtContext c) {
        List<Stmt.Branch> branches = new ArrayList<>();
        List<BlockContext> blocks = c.block();
        for (int i = 0; i < c.cond().size(); i++) {
            branches.add(new Stmt.Branch(exprs.cond(c.cond(i)), block(blocks.get(i))));
        }
        Block otherwise = c.ELSE() != null ? block(blocks.get(blocks.size() - 1)) : Block.EMPTY;
        return new Stmt.If(branches, otherwise, ctx.pos(c));
    }

    @Override
    public Stmt visitWhileStmt(WhileStmtContext c) {
        return new Stmt.While(exprs.cond(c.cond()), block(c.block()), false, ctx.pos(c));
    }

    @Override
    public Stmt visitDoWhileStmt(DoWhileStmtContext c) {
        return new Stmt.While(exprs.cond(c.cond()), block(c.block()), true, ctx.pos(c));
    }

    @Override
    public Stmt visitForStmt(ForStmtContext c) {
        String var = varName(c.forInit().variable());
        ctx.define(var);
        Expr init = c.forInit().value() == null ? null : exprs.value(c.forInit().value());
        ForCondContext fc = c.forCond();
        if (!varName(fc.variable()).equals(var)) {
            ctx.error(fc.variable(), "the for condition must test the loop variable " + var);
        }
        String cmp = comparison(fc.cmpOp().getText());
        Expr bound = exprs.value(fc.value());
        ForUpdateContext u = c.forUpdate();
        if (!varName(u.variable()).equals(var)) {
            ctx.error(u.variable(), "the for update must change the loop variable " + var);
        }
        String update;
        Expr step = null;
        if (u.call() != null) {
            update = "=";
            step = exprs.call(u.call());
        } else if (u.value() != null) {
            update = u.getChild(1).getText();
            step = exprs.value(u.value());
        } else {
            update = u.getChild(1).getText();
        }
        return new Stmt.For(var, init, cmp, bound, update, step, block(c.block()), ctx.pos(c));
    }

    private static String comparison(String op) {
        switch (op) {
            case "<":
            case "lt":
                return "lt";
            case "<=":
            case "le":
            case "leq":
                return "le";
            case ">":
            case "gt":
                return "gt";
            case ">=":
            case "ge":
            case "geq":
                return "ge";
            default:
                return op; // == and !=
        }
    }

    @Override
    public Stmt visitForeachStmt(ForeachStmtContext c) {
        String var = varName(c.variable());
        ctx.define(var);
        return new Stmt.Foreach(var, exprs.value(c.value()), block(c.block()), ctx.pos(c));
    }

    @Override
    public Stmt visitTryStmt(TryStmtContext c) {
        Block body = block(c.block(0));
        List<Stmt.Catch> catches = new ArrayList<>();
        for (CatchClauseContext cc : c.catchClause()) {
            catches.add(catchClause(cc));
        }
        Block fin = c.FINALLY() != null ? block(c.block(1)) : null;
        if (catches.isEmpty() && fin == null) {
            ctx.error(c.TRY().getSymbol(), "try needs a catch or a finally block");
        }
        return new Stmt.Try(body, catches, fin, ctx.pos(c));
    }

    private Stmt.Catch catchClause(CatchClauseContext cc) {
        String status = null;
        if (cc.ident() != null) {
            String written = cc.ident().getText();
            ActionStatus s = ActionStatus.byName(written); // any case: catch(fail_preconditions)
            if (s == null) {
                // DIARC reads an unknown status as none and takes every failure here; so does
                // this loader, with a warning (an error with -check -strict)
                ctx.warning(cc.ident().getStart(), "unknown action status '" + written + "' in catch"
                        + didYouMean(written, STATUS_NAMES) + " (expected FAIL, FAIL_PRECONDITIONS, ...);"
                        + " this catch takes every failure, as in DIARC");
            } else if (!s.isFailure() && s != ActionStatus.CANCEL) {
                ctx.error(cc.ident(), "catch(" + written + ") never runs: only failures (and CANCEL) are caught");
            } else {
                status = s.name();
            }
        }
        String var = null;
        if (cc.variable() != null) {
            var = varName(cc.variable());
            ctx.define(var);
        }
        return new Stmt.Catch(status, var, block(cc.block()), ctx.pos(cc));
    }

    @Override
    public Stmt visitExitStmt(ExitStmtContext c) {
        Expr status = null;
        Expr condition = null;
        if (!c.value().isEmpty()) {
            status = exitStatus(c.value(0));
        }
        if (c.value().size() > 1) {
            condition = exprs.value(c.value(1));
        }
        return new Stmt.Exit(status, condition, ctx.pos(c));
    }

    private Expr exitStatus(ValueContext v) {
        if (v instanceof NameValueContext) {
            String s = v.getText();
            ActionStatus status = ActionStatus.byName(s); // any case: exit(fail)
            if (status == null) {
                ctx.error(v, "unknown action status '" + s + "' in exit" + didYouMean(s, STATUS_NAMES)
                        + " (expected SUCCESS, FAIL, FAIL_PRECONDITIONS, ...)");
                return new Expr.Literal(new Symbol(s));
            }
            return new Expr.Literal(new Symbol(status.name()));
        }
        if (v instanceof VarValueContext) {
            return exprs.value(v);
        }
        ctx.error(v, "exit takes an action status such as FAIL_PRECONDITIONS, or a variable holding one");
        return exprs.value(v);
    }

    @Override
    public Stmt visitReturnStmt(ReturnStmtContext c) {
        return new Stmt.Return(ctx.pos(c));
    }

    @Override
    public Stmt visitAsyncStmt(AsyncStmtContext c) {
        Expr.Async a = new Expr.Async(block(c.block()), ctx.pos(c.ASYNC().getSymbol()));
        return withTargets(c.targets(), a, ctx.pos(c), "async");
    }

    @Override
    public Stmt visitJoinStmt(JoinStmtContext c) {
        return withTargets(c.targets(), exprs.join(c.join()), ctx.pos(c), "join");
    }

    @Override
    public Stmt visitCallStmt(CallStmtContext c) {
        return withTargets(c.targets(), exprs.call(c.call()), ctx.pos(c), null);
    }

    @Override
    public Stmt visitAssignStmt(AssignStmtContext c) {
        String target = varName(c.variable());
        ctx.define(target);
        return new Stmt.Assign(List.of(target), exprs.value(c.value()), ctx.pos(c));
    }

    /** {@code [targets =] value}: a statement on its own, or an assignment of its values. */
    private Stmt withTargets(TargetsContext t, Expr value, Pos p, String singleOnly) {
        if (t == null) {
            return new Stmt.Eval(value, p);
        }
        List<String> names = new ArrayList<>();
        for (VariableContext v : t.variable()) {
            String n = varName(v);
            ctx.define(n);
            names.add(n);
        }
        if (singleOnly != null && names.size() != 1) {
            ctx.error(t, singleOnly + " gives one value; assign it to one variable");
        }
        return new Stmt.Assign(names, value, p);
    }
}
