package io.goalmanager.goal;

import io.goalmanager.db.ActionEntry;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Unifier;

import java.util.List;
import java.util.Set;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.CopyOnWriteArraySet;

/**
 * What the Goal Manager must not do ({@code docs/goals.md#constraints}): actions it must not use
 * ({@code -badaction NAME}) and states it must not end up in ({@code -badstate PREDICATE}).
 * Applied when an action is selected for a goal and at every {@code act:} call. Thread-safe.
 */
public final class ActionConstraints {
    private final Set<String> badActions = new CopyOnWriteArraySet<>();
    private final List<Predicate> badStates = new CopyOnWriteArrayList<>();

    public void forbidAction(String name) {
        badActions.add(name);
    }

    public void forbidState(Predicate state) {
        badStates.add(state);
    }

    public Set<String> getBadActions() {
        return Set.copyOf(badActions);
    }

    public List<Predicate> getBadStates() {
        return List.copyOf(badStates);
    }

    public boolean isEmpty() {
        return badActions.isEmpty() && badStates.isEmpty();
    }

    /**
     * Why {@code entry} may not run with these (bound) effects, as a fail condition, or null when it
     * may: {@code forbidden(walk)} or {@code forbidden(at(self,lava))}.
     */
    public Term whyForbidden(ActionEntry entry, List<? extends Term> boundEffects) {
        if (badActions.contains(entry.getName())) {
            return new Predicate("forbidden", new Symbol(entry.getName()));
        }
        for (Term effect : boundEffects) {
            if (effect.isNegation()) {
                continue;
            }
            Predicate bad = badState(effect);
            if (bad != null) {
                return new Predicate("forbidden", bad);
            }
        }
        return null;
    }

    /** The bad state that {@code fact} would make hold, or null. */
    public Predicate badState(Term fact) {
        for (Predicate bad : badStates) {
            if (Unifier.unify(bad.untyped(), fact.untyped()) != null) {
                return bad;
            }
        }
        return null;
    }
}
