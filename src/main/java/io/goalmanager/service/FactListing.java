package io.goalmanager.service;

import com.fasterxml.jackson.databind.node.ArrayNode;
import io.goalmanager.belief.Belief;
import io.goalmanager.belief.PrologBelief;
import io.goalmanager.fol.Term;

import java.util.ArrayList;
import java.util.List;

/**
 * A belief's facts as an answer lists them (sorted text), bounded as a query's answer is: a
 * belief of a million facts is refused, not listed, so that no request has the service build an
 * answer of that size.
 */
final class FactListing {
    private FactListing() {
    }

    /** The most facts a listing gives: the belief's solutions bound. */
    static int bound(Belief belief) {
        return belief instanceof PrologBelief ? ((PrologBelief) belief).getLimits().maxSolutions()
                : PrologBelief.DEFAULT_SOLUTION_LIMIT;
    }

    /** Why {@code belief} is not listed ({@code what}: "the belief"), or null when it may be. */
    static String refusal(Belief belief, String what) {
        int bound = bound(belief);
        int held = belief.size();
        return held > bound ? what + " holds " + held + " facts, more than a listing gives (" + bound + ")" : null;
    }

    /** Adds the facts, sorted, to {@code out}. */
    static void addTo(Belief belief, ArrayNode out) {
        List<String> facts = new ArrayList<>();
        for (Term t : belief.facts()) {
            facts.add(t.toString());
        }
        facts.sort(null);
        facts.forEach(out::add);
    }
}
