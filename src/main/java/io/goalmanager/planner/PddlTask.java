package io.goalmanager.planner;

import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;

import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * A planning problem in PDDL, with what is needed to read a plan back.
 *
 * @param domain      the domain text
 * @param problem     the problem text
 * @param schemas     the domain's actions by PDDL name (the goal's helper action is not among them)
 * @param objects     every object and constant by PDDL name: the Goal Manager's symbol it stands for
 * @param init        the initial facts (untyped)
 * @param statics     the initial facts of predicates no action changes
 * @param goal        the goal literals (untyped)
 * @param notes       what was left out or approximated
 * @param unreachable why the goal cannot be reached whatever the search does (a goal fact no
 *                    action makes hold and that does not hold now), or null
 */
record PddlTask(String domain, String problem, Map<String, ActionSchema> schemas, Map<String, Symbol> objects,
                Set<Term> init, Set<Term> statics, List<Predicate> goal, List<String> notes, String unreachable) {
}
