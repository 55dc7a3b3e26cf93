package io.goalmanager.fol;

import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Set;

/**
 * A truth value with its reasons: what a condition check yields. {@code true} with the conditions
 * that held (and the bindings of their free variables), or {@code false} with the conditions that
 * did not hold. A primitive may return one instead of a boolean; a script tests it in {@code if}
 * like a boolean, and {@code exit(FAIL, !justification)} fails with its failure reasons.
 *
 * <p>This is the Goal Manager's counterpart of DIARC's {@code Justification} and
 * {@code ConditionJustification} (scripts naming those classes get this one), with the methods
 * DIARC scripts call on it: {@link #getValue}, {@link #getPredicates}, {@link #getFailedConditions},
 * {@link #getFailureReason}, {@link #getBindings}, {@link #getStep}, {@link #setStep}.
 *
 * <p>Everything but the step is immutable; the step (the action or condition the justification
 * is about) can be set once a script knows it, as DIARC scripts do before they exit with it.
 */
public final class Justification {
    private final boolean value;
    private final List<Predicate> conditions;
    private final List<Map<Variable, Symbol>> bindings;
    private volatile Predicate step;

    /** A bare truth value, without reasons. */
    public Justification(boolean value) {
        this(value, List.of(), List.of());
    }

    /** {@code condition} held ({@code value} true) or did not hold ({@code value} false). */
    public Justification(boolean value, Predicate condition) {
        this(value, condition == null ? List.of() : List.of(condition), List.of());
    }

    /** As {@link #Justification(boolean, Predicate)}, with the bindings of the condition's free variables. */
    public Justification(boolean value, Predicate condition, List<Map<Variable, Symbol>> bindings) {
        this(value, condition == null ? List.of() : List.of(condition), bindings);
    }

    /** Several conditions that all held, or that each did not hold. */
    public Justification(boolean value, List<Predicate> conditions) {
        this(value, conditions, List.of());
    }

    private Justification(boolean value, List<Predicate> conditions, List<Map<Variable, Symbol>> bindings) {
        this.value = value;
        this.conditions = List.copyOf(conditions);
        List<Map<Variable, Symbol>> copy = new ArrayList<>();
        if (bindings != null) {
            for (Map<Variable, Symbol> b : bindings) {
                copy.add(Map.copyOf(b));
            }
        }
        this.bindings = Collections.unmodifiableList(copy);
    }

    /**
     * The justification of a failure whose fail condition is {@code failCondition}: false, with the
     * conditions that did not hold ({@code not(p)} means p did not hold; {@code and(...)} gives one
     * per conjunct; any other reason r is the condition {@code not(r)}, so that the failure reason
     * is r again). Null gives a bare {@code false}.
     */
    public static Justification ofFailure(Term failCondition) {
        if (failCondition == null) {
            return new Justification(false);
        }
        List<Predicate> failed = new ArrayList<>();
        List<Symbol> parts = failCondition.getName().equals("and") && failCondition.size() > 0
                ? failCondition.getArgs() : List.of(failCondition);
        for (Symbol part : parts) {
            failed.add(negate(part instanceof Term ? Predicate.of((Term) part) : new Predicate(part.getName())));
        }
        return new Justification(false, failed);
    }

    /** The truth value. */
    public boolean getValue() {
        return value;
    }

    /** The conditions this justification is about, in order. */
    public List<Predicate> getPredicates() {
        return conditions;
    }

    /** The bindings of the conditions' free variables (empty when there were none to bind). */
    public List<Map<Variable, Symbol>> getBindings() {
        return bindings;
    }

    /** The values {@code variable} was bound to, in order, without repeats (empty for a false justification). */
    public Set<Symbol> getBindings(Variable variable) {
        Set<Symbol> out = new LinkedHashSet<>();
        if (value) {
            for (Map<Variable, Symbol> b : bindings) {
                Symbol s = b.get(variable);
                if (s != null) {
                    out.add(s);
                }
            }
        }
        return out;
    }

    /** The conditions that did not hold (with their bindings applied): empty for a true justification. */
    public List<Predicate> getFailedConditions() {
        if (value) {
            return List.of();
        }
        if (bindings.isEmpty()) {
            return conditions;
        }
        List<Predicate> out = new ArrayList<>();
        for (Predicate c : conditions) {
            for (Map<Variable, Symbol> b : bindings) {
                out.add(c.substitute(b));
            }
        }
        return out;
    }

    /** Why it is false: each failed condition negated ({@code not(p)} for p; p for {@code not(p)}). */
    public List<Predicate> getFailureReason() {
        List<Predicate> out = new ArrayList<>();
        for (Predicate c : getFailedConditions()) {
            out.add(negate(c));
        }
        return out;
    }

    /**
     * The fail condition of an action that fails with this justification: its failure reason, one
     * predicate, {@code and(...)} of several, or null when there is none. A true justification gives
     * its conditions instead, so that the reasons are never lost.
     */
    public Predicate toFailCondition() {
        List<Predicate> reasons = value ? conditions : getFailureReason();
        if (reasons.isEmpty()) {
            return null;
        }
        return reasons.size() == 1 ? reasons.get(0) : new Predicate("and", reasons);
    }

    /** The step (action or condition) this justification is about, or null. */
    public Predicate getStep() {
        return step;
    }

    /** Sets the step this justification is about. */
    public void setStep(Predicate step) {
        this.step = step;
    }

    private static Predicate negate(Predicate p) {
        if (p.isNegation() && p.get(0) instanceof Term) {
            return Predicate.of((Term) p.get(0));
        }
        return new Predicate("not", p);
    }

    /** {@code justification(true)}, {@code justification(on(a,b),false)}, or with several conditions {@code justification(and(p,q),true)}. */
    @Override
    public String toString() {
        if (conditions.isEmpty()) {
            return "justification(" + value + ")";
        }
        Predicate c = conditions.size() == 1 ? conditions.get(0) : new Predicate("and", conditions);
        return "justification(" + c + "," + value + ")";
    }

    @Override
    public boolean equals(Object o) {
        if (!(o instanceof Justification)) {
            return false;
        }
        Justification j = (Justification) o;
        return value == j.value && conditions.equals(j.conditions) && bindings.equals(j.bindings)
                && Objects.equals(step, j.step);
    }

    @Override
    public int hashCode() {
        return Objects.hash(value, conditions, bindings);
    }
}
