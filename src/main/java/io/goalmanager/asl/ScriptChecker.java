package io.goalmanager.asl;

import io.goalmanager.asl.ast.ActionDefinition;
import io.goalmanager.asl.ast.Block;
import io.goalmanager.asl.ast.CallKind;
import io.goalmanager.asl.ast.Expr;
import io.goalmanager.asl.ast.InterruptHook;
import io.goalmanager.asl.ast.Stmt;

import java.util.ArrayList;
import java.util.List;
import java.util.function.Predicate;

/**
 * Cross-file checks for {@code -check}: calls of actions that no loaded script defines are
 * warnings (a component may bring them at run time).
 */
public final class ScriptChecker {
    private ScriptChecker() {
    }

    /** Warnings for {@code act:} calls whose name {@code defined} does not know. */
    public static List<AslProblem> undefinedActions(LoadResult result, Predicate<String> defined) {
        List<AslProblem> out = new ArrayList<>();
        for (ActionDefinition d : result.definitions()) {
            List<Expr.Call> calls = new ArrayList<>();
            calls(d.body(), calls);
            for (InterruptHook h : d.hooks()) {
                if (h.call() != null) {
                    calls.add(h.call());
                }
            }
            for (Expr.Call c : calls) {
                if (c.kind() == CallKind.ACT && !defined.test(c.name())) {
                    out.add(new AslProblem(result.source(), c.pos().line(), c.pos().column(), AslProblem.Severity.WARNING,
                            "act:" + c.name() + " is not defined by any loaded script (a component may provide it)"));
                }
            }
        }
        return out;
    }

    /** {@code -check -strict}: the same problems, every warning made an error. */
    public static List<AslProblem> strict(List<AslProblem> problems) {
        List<AslProblem> out = new ArrayList<>(problems.size());
        for (AslProblem p : problems) {
            out.add(p.isError() ? p : new AslProblem(p.source(), p.line(), p.column(), AslProblem.Severity.ERROR,
                    p.message() + " [-strict]"));
        }
        return out;
    }

    /** Every call in a block, nested ones included. */
    public static void calls(Block b, List<Expr.Call> out) {
        for (Stmt s : b.statements()) {
            calls(s, out);
        }
    }

    private static void calls(Stmt s, List<Expr.Call> out) {
        if (s instanceof Stmt.Eval) {
            calls(((Stmt.Eval) s).expr(), out);
        } else if (s instanceof Stmt.Assign) {
            calls(((Stmt.Assign) s).value(), out);
        } else if (s instanceof Stmt.Declare) {
            if (((Stmt.Declare) s).init() != null) {
                calls(((Stmt.Declare) s).init(), out);
            }
        } else if (s instanceof Stmt.If) {
            for (Stmt.Branch br : ((Stmt.If) s).branches()) {
                calls(br.condition(), out);
                calls(br.body(), out);
            }
            calls(((Stmt.If) s).otherwise(), out);
        } else if (s instanceof Stmt.While) {
            calls(((Stmt.While) s).condition(), out);
            calls(((Stmt.While) s).body(), out);
        } else if (s instanceof Stmt.For) {
            Stmt.For f = (Stmt.For) s;
            if (f.step() != null) {
                calls(f.step(), out);
            }
            calls(f.body(), out);
        } else if (s instanceof Stmt.Foreach) {
            calls(((Stmt.Foreach) s).body(), out);
        } else if (s instanceof Stmt.Try) {
            Stmt.Try t = (Stmt.Try) s;
            calls(t.body(), out);
            for (Stmt.Catch c : t.catches()) {
                calls(c.body(), out);
            }
            if (t.finallyBlock() != null) {
                calls(t.finallyBlock(), out);
            }
        }
    }

    private static void calls(Expr e, List<Expr.Call> out) {
        if (e instanceof Expr.Call) {
            out.add((Expr.Call) e);
        } else if (e instanceof Expr.Async) {
            calls(((Expr.Async) e).body(), out);
        } else if (e instanceof Expr.Not) {
            calls(((Expr.Not) e).operand(), out);
        } else if (e instanceof Expr.And) {
            ((Expr.And) e).operands().forEach(x -> calls(x, out));
        } else if (e instanceof Expr.Or) {
            ((Expr.Or) e).operands().forEach(x -> calls(x, out));
        }
    }
}
