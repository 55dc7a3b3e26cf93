package io.goalmanager.execution.nodes.call;

import io.goalmanager.execution.ActionContext;
import io.goalmanager.execution.ActionFailure;
import io.goalmanager.execution.ExprNode;
import io.goalmanager.execution.Template;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Variable;
import io.goalmanager.goal.ActionStatus;

import java.util.List;
import java.util.Map;

/** {@code [actor.]obs:p(args)}: true when an observer sees p hold; free variables get bound. */
public final class ObsCallNode extends CallNode {
    private final String name;
    private final ExprNode actor;
    private final ExprNode[] args;
    private final String[] varNames;
    private final Template template;
    private final int nameSlot;

    /** As {@link GoalCallNode}; {@code template} binds the solution's values back to the argument variables. */
    public ObsCallNode(String name, int nameSlot, ExprNode actor, ExprNode[] args, String[] varNames, Template template) {
        this.name = name;
        this.nameSlot = nameSlot;
        this.actor = actor;
        this.args = args;
        this.varNames = varNames;
        this.template = template;
    }

    @Override
    public Object eval(ActionContext ctx) {
        Predicate p = predicateOf(name, nameSlot, args, varNames, ctx);
        List<Map<Variable, Symbol>> sol = observe(ctx, p);
        if (sol == null) {
            throw new ActionFailure(ActionStatus.FAIL_NOTFOUND, new Predicate("not",
                    new Predicate("found", new Predicate("observer", p))));
        }
        if (sol.isEmpty()) {
            return Boolean.FALSE;
        }
        bindBack(template, ctx, sol.get(0));
        return Boolean.TRUE;
    }
}
