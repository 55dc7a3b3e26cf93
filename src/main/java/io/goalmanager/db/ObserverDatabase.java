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

    /**
     * By the observed predicate's name, not {@code name/arity}: every condition and verified effect
     * of every action asks here, and the name is the bound term's own string (its hash kept in it),
     * where {@code name/arity} would be a string made and hashed per question.
     */
    private final Map<String, List<Observation>> byName = new ConcurrentHashMap<>();

    void add(ActionEntry e) {
        for (Predicate p : e.getObserves()) {
            byName.computeIfAbsent(p.getName(), k -> new CopyOnWriteArrayList<>()).add(new Observation(e, p));
        }
    }

    void remove(ActionEntry e) {
        for (Predicate p : e.getObserves()) {
            List<Observation> list = byName.get(p.getName());
            if (list != null) {
                list.removeIf(o -> o.observer() == e);
            }
        }
    }

    /** The observers whose observed predicate unifies with {@code p} (a {@code not(q)} is looked up as q). */
    public List<Observation> find(Term p) {
        if (byName.isEmpty()) {
            return List.of(); // no observers at all, the usual case
        }
        Term q = p.isNegation() && p.get(0) instanceof Term ? (Term) p.get(0) : p;
        List<Observation> list = byName.get(q.getName());
        if (list == null || list.isEmpty()) {
            return List.of();
        }
        List<Observation> out = new ArrayList<>(1);
        for (Observation o : list) {
            if (o.observes().size() == q.size() && Unifier.unify(o.observes(), q.untyped()) != null) {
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
