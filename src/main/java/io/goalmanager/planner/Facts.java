package io.goalmanager.planner;

import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Unifier;
import io.goalmanager.fol.Variable;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * Literals and plans over a set of ground facts (closed world, no rules): what the planner
 * checks plans with, and what the goal layer compares the live state with. Facts are untyped
 * (the belief ignores semantic types). Stateless.
 */
public final class Facts {
    private Facts() {
    }

    /** The untyped positive atom of a literal: {@code p} for {@code p} and for {@code not(p)}. */
    static Term atom(Predicate literal) {
        return literal.isNegation() ? (Term) literal.get(0) : literal;
    }

    /** Whether a literal whose variables are all bound holds: {@code p} is in the facts, {@code not(p)} is not. */
    static boolean holdsGround(Predicate literal, Set<Term> facts) {
        boolean in = facts.contains(atom(literal).untyped()); // Term and Predicate are equal by value
        return literal.isNegation() != in;
    }

    /**
     * Whether the literals hold together: their variables are existential and shared between
     * positive literals; a variable that occurs only in a negated literal means "no value".
     */
    public static boolean holds(List<Predicate> literals, Set<Term> facts) {
        List<Predicate> pos = new ArrayList<>();
        List<Predicate> neg = new ArrayList<>();
        for (Predicate l : literals) {
            (l.isNegation() ? neg : pos).add(l);
        }
        return solve(pos, 0, new HashMap<>(), neg, facts);
    }

    private static boolean solve(List<Predicate> pos, int i, Map<Variable, Symbol> b, List<Predicate> neg,
                                 Set<Term> facts) {
        if (i == pos.size()) {
            for (Predicate n : neg) {
                Term a = ((Term) Unifier.resolve(atom(n).untyped(), b));
                if (a.isGround() ? contains(facts, a) : anyMatch(a, facts)) {
                    return false;
                }
            }
            return true;
        }
        Term a = (Term) Unifier.resolve(pos.get(i).untyped(), b);
        if (a.isGround()) {
            return contains(facts, a) && solve(pos, i + 1, b, neg, facts);
        }
        for (Term f : facts) {
            Map<Variable, Symbol> nb = new HashMap<>(b);
            if (Unifier.unify(a, f, nb) && solve(pos, i + 1, nb, neg, facts)) {
                return true;
            }
        }
        return false;
    }

    private static boolean contains(Set<Term> facts, Term a) {
        return facts.contains(a);
    }

    private static boolean anyMatch(Term pattern, Set<Term> facts) {
        for (Term f : facts) {
            if (Unifier.unify(pattern, f) != null) {
                return true;
            }
        }
        return false;
    }

    /** The facts after {@code step}: deletes first (a pattern deletes every match), then adds. */
    public static Set<Term> apply(Set<Term> facts, PlanStep step) {
        Set<Term> out = new HashSet<>(facts);
        for (Predicate d : step.del()) {
            Term a = d.untyped();
            if (a.isGround()) {
                out.remove(a);
            } else {
                out.removeIf(f -> Unifier.unify(a, f) != null);
            }
        }
        for (Predicate p : step.add()) {
            out.add(Predicate.of(p.untyped()));
        }
        return out;
    }

    /** The facts after all of {@code steps}. */
    public static Set<Term> apply(Set<Term> facts, List<PlanStep> steps) {
        Set<Term> s = facts;
        for (PlanStep st : steps) {
            s = apply(s, st);
        }
        return s;
    }

    /**
     * Checks a plan from {@code facts}: the index of the first step whose pre-conditions do not
     * hold when it comes, {@code steps.size()} when the steps run but {@code goal} does not hold
     * at the end, -1 when the plan works.
     */
    public static int firstFailure(List<PlanStep> steps, Set<Term> facts, List<Predicate> goal) {
        Set<Term> s = facts;
        for (int i = 0; i < steps.size(); i++) {
            PlanStep st = steps.get(i);
            for (Predicate p : st.pre()) {
                // a variable left in a pre-condition is one only a negated literal has: "no value"
                if (!(p.isGround() ? holdsGround(p, s) : holds(List.of(p), s))) {
                    return i;
                }
            }
            s = apply(s, st);
        }
        return holds(goal, s) ? -1 : steps.size();
    }
}
