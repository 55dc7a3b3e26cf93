package io.goalmanager.db;

import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Unifier;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;

/**
 * The observers (actions that can observe whether a predicate holds), indexed by the predicates
 * they observe. Maintained by the {@link ActionDatabase}.
 */
public final class ObserverDatabase {
    /** An observer and one predicate it observes. */
    public record Observation(ActionEntry observer, Predicate observes) {
    }

    private final Map<String, List<Observation>> byFunctor = new ConcurrentHashMap<>();

    void add(ActionEntry e) {
        for (Predicate p : e.getObserves()) {
            byFunctor.computeIfAbsent(p.getFunctor(), k -> new CopyOnWriteArrayList<>()).add(new Observation(e, p));
        }
    }

    void remove(ActionEntry e) {
        for (Predicate p : e.getObserves()) {
            List<Observation> list = byFunctor.get(p.getFunctor());
            if (list != null) {
                list.removeIf(o -> o.observer() == e);
            }
        }
    }

    /** The observers whose observed predicate unifies with {@code p} (a {@code not(q)} is looked up as q). */
    public List<Observation> find(Term p) {
        Term q = p.isNegation() && p.get(0) instanceof Term ? (Term) p.get(0) : p;
        List<Observation> list = byFunctor.get(q.getFunctor());
        if (list == null || list.isEmpty()) {
            return List.of();
        }
        List<Observation> out = new ArrayList<>(1);
        for (Observation o : list) {
            if (Unifier.unify(o.observes(), q.untyped()) != null) {
                out.add(o);
            }
        }
        return out;
    }

    /** True when some observer can observe {@code p}. */
    public boolean canObserve(Term p) {
        return !find(p).isEmpty();
    }
}
