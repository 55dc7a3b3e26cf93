package io.goalmanager.planner;

import io.goalmanager.fol.Term;

import java.util.List;
import java.util.Set;

/**
 * What a planner found.
 *
 * @param outcome FOUND, or why not
 * @param steps   the plan (empty unless FOUND; empty and FOUND when the goal holds already)
 * @param notes   what of the Action Database and the belief could not be translated (and so was
 *                left out or approximated), one line each
 * @param domain  the PDDL domain given to the planner ({@code ""} when none was made)
 * @param problem the PDDL problem
 * @param statics facts of predicates no action changes, as the planner saw them (rules included):
 *                what a check of the rest of the plan against the live state adds to its facts
 * @param millis  time spent
 * @param message a short explanation for a plan not FOUND
 */
public record Plan(Outcome outcome, List<PlanStep> steps, List<String> notes, String domain, String problem,
                   Set<Term> statics, long millis, String message) {
    /** How planning ended. */
    public enum Outcome {
        /** A plan was found (and checked against the model). */
        FOUND,
        /** No plan exists in the model (the search space was exhausted or the goal is unreachable). */
        NO_PLAN,
        /** No plan was found within the time bound. */
        TIMEOUT,
        /** The planner failed (a translation it could not read, an internal error). */
        FAILED
    }

    public Plan {
        steps = List.copyOf(steps);
        notes = List.copyOf(notes);
        statics = Set.copyOf(statics);
    }

    /** True when a plan was found. */
    public boolean found() {
        return outcome == Outcome.FOUND;
    }
}
