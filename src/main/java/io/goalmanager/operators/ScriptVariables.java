package io.goalmanager.operators;

import io.goalmanager.fol.Symbol;

/**
 * Tells script variables from other values, for scripts that ask: DIARC scripts call these on
 * {@code edu.tufts.hrilab.action.util.Utilities} ({@code op:invokeStaticMethod(
 * "edu.tufts.hrilab.action.util.Utilities", "isScriptVariable", !arg)}), which resolves to this class.
 * An observer script uses it to see whether the predicate it is asked about has a free variable.
 */
public final class ScriptVariables {
    private ScriptVariables() {
    }

    /** True for a role or local variable, {@code ?x} or {@code !x} (a Prolog-style {@code X} is not one). */
    public static boolean isScriptVariable(Symbol value) {
        return value != null && value.isVariable() && isScriptVariable(value.getName());
    }

    /** True for text naming a role or local variable: {@code ?x}, {@code !x}. */
    public static boolean isScriptVariable(String value) {
        return value != null && (value.startsWith("?") || value.startsWith("!"));
    }

    /** True for a local variable {@code !x}. */
    public static boolean isLocalVariable(Symbol value) {
        return value != null && value.isVariable() && isLocalVariable(value.getName());
    }

    /** True for text naming a local variable {@code !x}. */
    public static boolean isLocalVariable(String value) {
        return value != null && value.startsWith("!");
    }
}
