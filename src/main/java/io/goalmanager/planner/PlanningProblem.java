package io.goalmanager.planner;

import io.goalmanager.action.ActionConstraints;
import io.goalmanager.db.ActionEntry;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;

import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.function.Function;

/**
 * What to plan for.
 *
 * @param goal          literals that must all hold at the end: {@code on(a,b)}, {@code not(open(door))};
 *                      variables are existential ({@code at(self,?room)}: any room), except in a
 *                      negated literal of their own ({@code not(holding(self,?x))}: nothing held)
 * @param actor         who acts: {@code ?actor} of every step
 * @param actions       the actions that may be used (observers and actions without effects are
 *                      left out by the planner itself)
 * @param facts         the ground facts of the state to start from
 * @param beliefQuery   answers questions about predicates no action changes (so that Prolog rules
 *                      defining them count, as seen now), or null to use {@code facts} alone
 * @param constraints   {@code -badaction} / {@code -badstate}: forbidden steps are never planned;
 *                      may be null
 * @param timeoutMillis time bound of the whole call
 */
public record PlanningProblem(List<Predicate> goal, Symbol actor, List<ActionEntry> actions, Set<Term> facts,
                              Function<Term, List<Map<Variable, Symbol>>> beliefQuery,
                              ActionConstraints constraints, long timeoutMillis) {
    public PlanningProblem {
        goal = List.copyOf(goal);
        actions = List.copyOf(actions);
        facts = Set.copyOf(facts);
        if (timeoutMillis <= 0) {
            throw new IllegalArgumentException("timeoutMillis must be positive");
        }
    }
}
