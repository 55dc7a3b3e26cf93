package io.goalmanager.execution.nodes.value;

import io.goalmanager.execution.ActionContext;
import io.goalmanager.execution.ExprNode;
import io.goalmanager.execution.Template;

/** A predicate value: bound variables substituted, unbound ones left free. */
public final class TermValueNode extends ExprNode {
    private final Template template;

    public TermValueNode(Template template) {
        this.template = template;
    }

    @Override
    public Object eval(ActionContext ctx) {
        return bind(template, ctx);
    }
}
