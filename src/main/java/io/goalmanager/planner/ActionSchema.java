package io.goalmanager.planner;

import io.goalmanager.db.ActionEntry;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Variable;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * One PDDL action made from an Action Database entry (an entry with a disjunctive condition gives
 * one schema per choice): its parameters (the entry's input roles, then the free variables its
 * pre-conditions bind, such as {@code !start} in {@code pre : at(!start)}), and its literals with
 * {@code ?actor} already replaced by the planning actor. Literals are untyped.
 *
 * @param entry      the action
 * @param pddlName   its name in the domain
 * @param params     the parameters, the {@code roleCount} input roles first
 * @param paramTypes the PDDL type of each parameter ({@code object}, {@code (either block untyped)})
 * @param roleCount  how many parameters are input roles (the rest are bound by the conditions when
 *                   the action runs)
 * @param pre        condition literals ({@code not(p)} for a negative one)
 * @param add        facts it makes hold
 * @param del        facts it retracts; variables not among the parameters stand for any value
 */
record ActionSchema(ActionEntry entry, String pddlName, List<Variable> params, List<String> paramTypes,
                    int roleCount, List<Predicate> pre, List<Predicate> add, List<Predicate> del) {

    /**
     * The step this action is with these parameter values.
     *
     * @param values   the values as the plan gives them (typed where the Goal Manager knew a type)
     * @param actor    the planning actor
     */
    PlanStep ground(List<Symbol> values, Symbol actor) {
        Map<Variable, Symbol> b = new HashMap<>();
        for (int i = 0; i < params.size(); i++) {
            b.put(params.get(i), values.get(i).untyped());
        }
        return new PlanStep(entry, actor, values.subList(0, roleCount), bind(pre, b), bind(add, b), bind(del, b));
    }

    /** The bindings of the entry's own variables ({@code ?actor} and its roles) for these values. */
    Map<Variable, Symbol> bindings(List<Symbol> values, Symbol actor) {
        Map<Variable, Symbol> b = new HashMap<>();
        b.put(new Variable("?actor"), actor);
        for (int i = 0; i < params.size(); i++) {
            b.put(params.get(i), values.get(i));
        }
        return b;
    }

    private static List<Predicate> bind(List<Predicate> lits, Map<Variable, Symbol> b) {
        List<Predicate> out = new ArrayList<>(lits.size());
        for (Predicate p : lits) {
            out.add(p.substitute(b));
        }
        return out;
    }
}
