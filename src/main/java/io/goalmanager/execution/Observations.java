package io.goalmanager.execution;

import io.goalmanager.action.ActionStatus;
import io.goalmanager.action.Values;
import io.goalmanager.asl.ast.Observability;
import io.goalmanager.db.ActionEntry;
import io.goalmanager.db.ObserverDatabase;
import io.goalmanager.db.PrimitiveEntry;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;
import org.apache.logging.log4j.LogManager;
import org.apache.logging.log4j.Logger;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * Whether a predicate holds for a goal: observed by an observer (a primitive or a script that
 * declares {@code observes}) when one exists and the mode allows, else inferred from the belief.
 */
final class Observations {
    private static final Logger TRACE = LogManager.getLogger("io.goalmanager.trace");
    static final List<Map<Variable, Symbol>> NO = List.of();
    static final List<Map<Variable, Symbol>> YES = List.of(Map.of());

    private Observations() {
    }

    /**
     * The solutions of {@code p} (empty when it does not hold): observed when an observer exists
     * (and the mode allows), else inferred from the belief.
     */
    static List<Map<Variable, Symbol>> holds(ActionInterpreter interp, ActionContext ctx, Predicate p,
                                             Observability mode) {
        if (mode != Observability.INFER) {
            List<Map<Variable, Symbol>> seen = observeOnly(interp, ctx, p);
            if (seen != null) {
                return seen;
            }
            if (mode == Observability.OBSERVE && !interp.simulate) {
                return NO;
            }
        }
        if (p.isGround()) {
            return interp.state.holds(p) ? YES : NO; // nothing to bind: the cheaper question
        }
        return interp.state.query(p);
    }

    /**
     * Observes {@code p} ({@code not(q)}: observes q and negates): its solutions, or null when no
     * observer can observe it (always null in a simulation: primitives are not invoked).
     */
    static List<Map<Variable, Symbol>> observeOnly(ActionInterpreter interp, ActionContext ctx, Predicate p) {
        boolean negated = p.isNegation() && p.get(0) instanceof Term;
        Term q = negated ? (Term) p.get(0) : p;
        List<ObserverDatabase.Observation> observers = interp.env.db.getObservers().find(q);
        boolean simulate = interp.simulate;
        if (observers.isEmpty() || (simulate && allPrimitive(observers))) {
            return null;
        }
        List<Map<Variable, Symbol>> result = NO;
        for (ObserverDatabase.Observation o : observers) {
            if (simulate && o.observer().isPrimitive()) {
                continue;
            }
            List<Map<Variable, Symbol>> r = callObserver(interp, ctx, o.observer(), o.observes(), Predicate.of(q));
            if (!r.isEmpty()) {
                result = r;
                break;
            }
        }
        if (negated) {
            return result.isEmpty() ? YES : NO;
        }
        return result;
    }

    private static boolean allPrimitive(List<ObserverDatabase.Observation> list) {
        for (ObserverDatabase.Observation o : list) {
            if (!o.observer().isPrimitive()) {
                return false;
            }
        }
        return true;
    }

    @SuppressWarnings("unchecked")
    private static List<Map<Variable, Symbol>> callObserver(ActionInterpreter interp, ActionContext ctx,
                                                            ActionEntry observer, Predicate pattern, Predicate q) {
        long goalId = interp.goalId;
        ContextRecord rec = ctx.record.child(ContextRecord.Kind.OBSERVATION, observer.getName() + "(" + q + ")");
        Object r;
        try {
            if (observer instanceof PrimitiveEntry) {
                r = interp.callPrimitive(ctx, (PrimitiveEntry) observer, new Object[] {q}, ctx.actor);
            } else {
                Map<Variable, Symbol> observed = new HashMap<>();
                if (!io.goalmanager.fol.Unifier.match(pattern.untyped(), q.untyped(), observed)) {
                    observed.clear();
                }
                r = MultiValue.single(interp.invoke(ctx, observer, new Object[] {q}, ctx.actor, observed));
            }
        } catch (ActionFailure f) {
            rec.end(f.getStatus(), f.getCondition());
            TRACE.warn("goal {}: observer {} failed on {}: {}", goalId, observer.getName(), q, f.getMessage());
            return NO;
        }
        if (!(r instanceof List)) {
            rec.end(ActionStatus.FAIL_RETURNVALUE, null);
            TRACE.warn("goal {}: observer {} returned {} instead of a list of bindings", goalId, observer.getName(),
                    r == null ? "null" : r.getClass().getName());
            return NO;
        }
        List<Map<Variable, Symbol>> out = new ArrayList<>();
        for (Object m : (List<Object>) r) {
            if (!(m instanceof Map)) {
                rec.end(ActionStatus.FAIL_RETURNVALUE, null);
                return NO;
            }
            Map<Variable, Symbol> b = new HashMap<>();
            for (Map.Entry<Object, Object> e : ((Map<Object, Object>) m).entrySet()) {
                if (e.getKey() instanceof Variable && e.getValue() != null) {
                    b.put((Variable) e.getKey(), Values.toSymbol(e.getValue()));
                }
            }
            out.add(b);
        }
        rec.end(ActionStatus.SUCCESS, null);
        return out;
    }
}
