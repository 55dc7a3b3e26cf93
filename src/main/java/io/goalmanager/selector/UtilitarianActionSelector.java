package io.goalmanager.selector;

import io.goalmanager.db.ActionDatabase;
import io.goalmanager.fol.Predicate;
import io.goalmanager.state.StateMachine;

import java.util.List;

/** The default selector: the highest utility {@code benefit - cost}; on a tie, the action loaded first. */
public class UtilitarianActionSelector implements ActionSelector {
    @Override
    public ActionDatabase.Candidate select(Predicate goal, List<ActionDatabase.Candidate> candidates, StateMachine state) {
        ActionDatabase.Candidate best = null;
        double bestUtility = Double.NEGATIVE_INFINITY;
        for (ActionDatabase.Candidate c : candidates) {
            double u = c.entry().getBenefit() - c.entry().getCost();
            if (best == null || u > bestUtility
                    || (u == bestUtility && c.entry().getOrder() < best.entry().getOrder())) {
                best = c;
                bestUtility = u;
            }
        }
        return best;
    }
}
