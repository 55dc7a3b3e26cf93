package io.goalmanager.execution;

import io.goalmanager.annotations.ConditionType;
import io.goalmanager.asl.ast.Observability;
import io.goalmanager.db.ActionEntry;

import java.util.Map;

/**
 * An action compiled once for execution: the slots of its variables, its roles, conditions and
 * effects as templates, the body as a tree of nodes (scripts) and its interrupt hooks.
 */
final class CompiledAction {
    /** One CNF clause: holds when one of its atoms holds. */
    static final class Clause {
        final ConditionType kind;
        final Atom[] atoms;

        Clause(ConditionType kind, Atom[] atoms) {
            this.kind = kind;
            this.atoms = atoms;
        }
    }

    /** One predicate of a clause. */
    static final class Atom {
        final Template template;
        final Observability mode;

        Atom(Template template, Observability mode) {
            this.template = template;
            this.mode = mode;
        }
    }

    /** One effect. */
    static final class Effect {
        final Template template;
        final Observability mode;

        Effect(Template template, Observability mode) {
            this.template = template;
            this.mode = mode;
        }
    }

    final ActionEntry entry;
    final Map<String, Integer> slotIndex;
    final Class<?>[] slotTypes;
    final int[] inputSlots;
    final ExprNode[] inputDefaults;
    final int[] returnSlots;
    final ExprNode[] returnDefaults;
    final Clause[] pre;
    final Clause[] overall;
    final Clause[] obligation;
    final Effect[] always;
    final Effect[] success;
    final Effect[] failure;
    final Effect[] nonperf;
    final StmtNode body;
    final ExprNode[] cancelHooks;
    final ExprNode[] suspendHooks;
    final ExprNode[] resumeHooks;
    /** True when some success or always effect may be observed after the body (computed once). */
    final boolean verifiesEffects;

    CompiledAction(ActionEntry entry, Map<String, Integer> slotIndex, Class<?>[] slotTypes, int[] inputSlots,
                   ExprNode[] inputDefaults, int[] returnSlots, ExprNode[] returnDefaults,
                   Clause[] pre, Clause[] overall, Clause[] obligation,
                   Effect[] always, Effect[] success, Effect[] failure, Effect[] nonperf,
                   StmtNode body, ExprNode[] cancelHooks, ExprNode[] suspendHooks, ExprNode[] resumeHooks) {
        this.entry = entry;
        this.slotIndex = slotIndex;
        this.slotTypes = slotTypes;
        this.inputSlots = inputSlots;
        this.inputDefaults = inputDefaults;
        this.returnSlots = returnSlots;
        this.returnDefaults = returnDefaults;
        this.pre = pre;
        this.overall = overall;
        this.obligation = obligation;
        this.always = always;
        this.success = success;
        this.failure = failure;
        this.nonperf = nonperf;
        this.body = body;
        this.cancelHooks = cancelHooks;
        this.suspendHooks = suspendHooks;
        this.resumeHooks = resumeHooks;
        this.verifiesEffects = observable(always) || observable(success);
    }

    private static boolean observable(Effect[] effects) {
        for (Effect e : effects) {
            if (e.mode != io.goalmanager.asl.ast.Observability.INFER) {
                return true;
            }
        }
        return false;
    }

    int slotCount() {
        return slotTypes.length;
    }
}
