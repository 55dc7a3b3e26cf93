package io.goalmanager.execution.nodes.call;

import io.goalmanager.execution.ActionContext;
import io.goalmanager.execution.ExprNode;
import io.goalmanager.execution.GoalSolver;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;

/** {@code [actor.]goal:p(args)}: a sub-goal, reached through the goal layer. */
public final class GoalCallNode extends CallNode {
    private final String name;
    private final ExprNode actor;
    private final ExprNode[] args;
    private final String[] varNames;
    private final int nameSlot;

    /**
     * @param nameSlot the slot of the variable holding the whole predicate ({@code goal:!state}), or -1
     * @param varNames per argument, the variable's name when it is one (left free when unbound), else null
     */
    public GoalCallNode(String name, int nameSlot, ExprNode actor, ExprNode[] args, String[] varNames) {
        this.name = name;
        this.nameSlot = nameSlot;
        this.actor = actor;
        this.args = args;
        this.varNames = varNames;
    }

    @Override
    public Object eval(ActionContext ctx) {
        Predicate goal = predicateOf(name, nameSlot, args, varNames, ctx);
        Symbol who = actorOf(actor, ctx);
        GoalSolver solver = goalSolver(ctx);
        if (solver == null) {
            throw notFound("goal:" + name);
        }
        solver.achieve(ctx, goal, who);
        return Boolean.TRUE;
    }
}
