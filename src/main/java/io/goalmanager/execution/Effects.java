package io.goalmanager.execution;

import io.goalmanager.asl.ast.Observability;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;
import io.goalmanager.state.ChangeCause;
import org.apache.logging.log4j.LogManager;
import org.apache.logging.log4j.Logger;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;

/** An action's effects, bound to its variables: judged against the constraints, applied, verified. */
final class Effects {
    private static final Logger TRACE = LogManager.getLogger("io.goalmanager.trace");

    private Effects() {
    }

    /**
     * Why the constraints forbid this action with its current bindings, or null: a bad action, or
     * a success or always effect (side effects included) that is ground and makes a bad state hold.
     * Effects with variables still free are judged once the conditions have bound them.
     */
    static Term forbidden(ActionInterpreter interp, ActionContext ctx, CompiledAction code) {
        if (interp.env.constraints.isEmpty()) {
            return null;
        }
        List<Term> effects = new ArrayList<>(code.always.length + code.success.length);
        for (CompiledAction.Effect e : code.always) {
            Predicate p = e.template.bind(ctx.slots);
            if (p.isGround()) {
                effects.add(p);
            }
        }
        for (CompiledAction.Effect e : code.success) {
            Predicate p = e.template.bind(ctx.slots);
            if (p.isGround()) {
                effects.add(p);
            }
        }
        return interp.env.constraints.whyForbidden(code.entry, effects);
    }

    static void apply(ActionInterpreter interp, ActionContext ctx, CompiledAction.Effect[] effects) {
        apply(interp, ctx, effects, null);
    }

    /**
     * As {@link #apply(ActionInterpreter, ActionContext, CompiledAction.Effect[])}; {@code bound}
     * (may be null, as may its entries) holds effects {@link #verify} bound already, with the
     * same slots: not bound again.
     */
    static void apply(ActionInterpreter interp, ActionContext ctx, CompiledAction.Effect[] effects, Predicate[] bound) {
        if (effects.length == 0) {
            return;
        }
        ChangeCause cause = null;
        for (int i = 0; i < effects.length; i++) {
            CompiledAction.Effect e = effects[i];
            Predicate p = bound != null && bound[i] != null ? bound[i] : e.template.bind(ctx.slots);
            if (!p.isGround() && !p.isNegation()) {
                TRACE.warn("goal {}: effect {} of {} has unbound variables and is not asserted", interp.goalId, p,
                        ctx.entry.getName());
                continue;
            }
            if (cause == null) {
                cause = new ChangeCause(interp.goalId, ctx.record::getText);
            }
            interp.state.applyEffect(p, cause);
        }
    }

    /** As {@link #apply}, on the way out of a failed or cancelled action: a problem is logged. */
    static void applyQuietly(ActionInterpreter interp, ActionContext ctx, CompiledAction.Effect[] effects) {
        try {
            apply(interp, ctx, effects);
        } catch (RuntimeException e) {
            TRACE.warn("goal {}: effects of {} could not be applied: {}", interp.goalId, ctx.entry.getName(),
                    e.getMessage());
        }
    }

    /**
     * Null when every observable effect is observed to hold; else the first that is not, negated.
     * The effects bound on the way are put in {@code bound} (when not null) by index.
     */
    static Term verify(ActionInterpreter interp, ActionContext ctx, CompiledAction.Effect[] effects, Predicate[] bound) {
        for (int i = 0; i < effects.length; i++) {
            CompiledAction.Effect e = effects[i];
            if (e.mode == Observability.INFER) {
                continue;
            }
            Predicate p = e.template.bind(ctx.slots);
            if (bound != null) {
                bound[i] = p;
            }
            List<Map<Variable, Symbol>> seen = Observations.observeOnly(interp, ctx, p);
            if (seen == null) {
                if (e.mode == Observability.OBSERVE && !interp.simulate) {
                    return new Predicate("not", new Predicate("observable", p)); // flagged observable, no observer
                }
                continue; // nobody can observe it: assumed to hold
            }
            if (seen.isEmpty()) {
                return Conditions.negate(p);
            }
        }
        return null;
    }
}
