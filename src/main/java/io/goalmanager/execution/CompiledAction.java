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

    private CompiledAction(Builder b) {
        this.entry = b.entry;
        this.slotIndex = b.slotIndex;
        this.slotTypes = b.slotTypes;
        this.inputSlots = b.inputSlots;
        this.inputDefaults = b.inputDefaults;
        this.returnSlots = b.returnSlots;
        this.returnDefaults = b.returnDefaults;
        this.pre = b.pre;
        this.overall = b.overall;
        this.obligation = b.obligation;
        this.always = b.always;
        this.success = b.success;
        this.failure = b.failure;
        this.nonperf = b.nonperf;
        this.body = b.body;
        this.cancelHooks = b.cancelHooks;
        this.suspendHooks = b.suspendHooks;
        this.resumeHooks = b.resumeHooks;
        this.verifiesEffects = observable(always) || observable(success);
    }

    /** A builder for the action of {@code entry} (null for a goal's top level); what is not set is empty. */
    static Builder builder(ActionEntry entry) {
        return new Builder(entry);
    }

    /** Collects the parts of a compiled action: its slots, roles, conditions, effects, body and hooks. */
    static final class Builder {
        private static final ExprNode[] NO_EXPRS = new ExprNode[0];
        private static final Clause[] NO_CLAUSES = new Clause[0];
        private static final Effect[] NO_EFFECTS = new Effect[0];

        private final ActionEntry entry;
        private Map<String, Integer> slotIndex = Map.of();
        private Class<?>[] slotTypes = new Class<?>[0];
        private int[] inputSlots = new int[0];
        private ExprNode[] inputDefaults = NO_EXPRS;
        private int[] returnSlots = new int[0];
        private ExprNode[] returnDefaults = NO_EXPRS;
        private Clause[] pre = NO_CLAUSES;
        private Clause[] overall = NO_CLAUSES;
        private Clause[] obligation = NO_CLAUSES;
        private Effect[] always = NO_EFFECTS;
        private Effect[] success = NO_EFFECTS;
        private Effect[] failure = NO_EFFECTS;
        private Effect[] nonperf = NO_EFFECTS;
        private StmtNode body;
        private ExprNode[] cancelHooks = NO_EXPRS;
        private ExprNode[] suspendHooks = NO_EXPRS;
        private ExprNode[] resumeHooks = NO_EXPRS;

        private Builder(ActionEntry entry) {
            this.entry = entry;
        }

        /** Every variable's slot by name ({@code ?actor} is slot 0) and each slot's declared type. */
        Builder slots(Map<String, Integer> index, Class<?>[] types) {
            this.slotIndex = index;
            this.slotTypes = types;
            return this;
        }

        /** The slots of the input roles, and each one's default value (null for none). */
        Builder inputs(int[] slots, ExprNode[] defaults) {
            this.inputSlots = slots;
            this.inputDefaults = defaults;
            return this;
        }

        /** The slots of the return roles, and each one's default value (null for none). */
        Builder returns(int[] slots, ExprNode[] defaults) {
            this.returnSlots = slots;
            this.returnDefaults = defaults;
            return this;
        }

        /** The conditions in CNF, by kind. */
        Builder conditions(Clause[] pre, Clause[] overall, Clause[] obligation) {
            this.pre = pre;
            this.overall = overall;
            this.obligation = obligation;
            return this;
        }

        /** The effects, by kind. */
        Builder effects(Effect[] always, Effect[] success, Effect[] failure, Effect[] nonperf) {
            this.always = always;
            this.success = success;
            this.failure = failure;
            this.nonperf = nonperf;
            return this;
        }

        /** The script's body (null for a primitive). */
        Builder body(StmtNode body) {
            this.body = body;
            return this;
        }

        /** The {@code onInterrupt} hooks, by signal. */
        Builder hooks(ExprNode[] cancel, ExprNode[] suspend, ExprNode[] resume) {
            this.cancelHooks = cancel;
            this.suspendHooks = suspend;
            this.resumeHooks = resume;
            return this;
        }

        CompiledAction build() {
            return new CompiledAction(this);
        }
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
