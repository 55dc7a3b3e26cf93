package io.goalmanager.execution.nodes.value;

import io.goalmanager.execution.ActionContext;
import io.goalmanager.execution.ExprNode;
import io.goalmanager.execution.Values;

/** A string with {@code ?x}/{@code !x} replaced by the values of bound variables. */
public final class TextNode extends ExprNode {
    private final String[] literals;
    private final int[] slots;
    private final String[] names;

    /** literal0 var0 literal1 var1 ... literalN: {@code slots.length == literals.length - 1}. */
    public TextNode(String[] literals, int[] slots, String[] names) {
        this.literals = literals;
        this.slots = slots;
        this.names = names;
    }

    @Override
    public Object eval(ActionContext ctx) {
        if (slots.length == 0) {
            return literals[0];
        }
        Object[] values = slots(ctx);
        StringBuilder sb = new StringBuilder(literals[0]);
        for (int i = 0; i < slots.length; i++) {
            Object v = values[slots[i]];
            sb.append(v == null ? names[i] : Values.print(v)).append(literals[i + 1]);
        }
        return sb.toString();
    }
}
