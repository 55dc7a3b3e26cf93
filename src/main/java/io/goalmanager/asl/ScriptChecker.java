package io.goalmanager.asl;

import io.goalmanager.asl.ast.ActionDefinition;
import io.goalmanager.asl.ast.Block;
import io.goalmanager.asl.ast.CallKind;
import io.goalmanager.asl.ast.Expr;
import io.goalmanager.asl.ast.InterruptHook;
import io.goalmanager.asl.ast.TreeWalker;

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
        new TreeWalker() {
            @Override
            public Void visitCall(Expr.Call c) {
                out.add(c); // a call's arguments are values: no call inside
                return null;
            }
        }.walk(b);
    }
}
