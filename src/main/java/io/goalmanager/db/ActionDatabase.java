package io.goalmanager.db;

import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Unifier;
import io.goalmanager.fol.Variable;
import io.goalmanager.fol.Symbol;

import java.util.ArrayList;
import java.util.Collection;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.atomic.AtomicLong;

/**
 * The Action Database: action scripts and primitives together, looked up by name and number of
 * arguments, or by the effects that could reach a goal. Entries can be added and removed at run
 * time; listeners are told. Thread-safe.
 */
public final class ActionDatabase {
    /** An action whose post-condition unifies with a goal, and the bindings of that unification. */
    public record Candidate(ActionEntry entry, Predicate effect, Map<Variable, Symbol> bindings) {
    }

    private final Map<String, List<ActionEntry>> byName = new ConcurrentHashMap<>();
    private final Map<String, List<ActionEntry>> byEffect = new ConcurrentHashMap<>();
    private final List<ActionEntry> all = new CopyOnWriteArrayList<>();
    private final ObserverDatabase observers = new ObserverDatabase();
    private final List<DatabaseListener> listeners = new CopyOnWriteArrayList<>();
    private final AtomicLong order = new AtomicLong();
    private final AtomicLong version = new AtomicLong();

    /** Adds an entry (it gets the next load-order position). */
    public void add(ActionEntry e) {
        synchronized (this) {
            e.setOrder(order.incrementAndGet());
            all.add(e);
            byName.computeIfAbsent(e.getName(), k -> new CopyOnWriteArrayList<>()).add(e);
            for (Predicate p : e.getPostConditions()) {
                byEffect.computeIfAbsent(p.getFunctor(), k -> new CopyOnWriteArrayList<>()).add(e);
            }
            observers.add(e);
            version.incrementAndGet();
        }
        for (DatabaseListener l : listeners) {
            l.entryAdded(e);
        }
    }

    /** Removes an entry; returns false when it was not there. */
    public boolean remove(ActionEntry e) {
        synchronized (this) {
            if (!all.remove(e)) {
                return false;
            }
            List<ActionEntry> named = byName.get(e.getName());
            if (named != null) {
                named.remove(e);
            }
            for (Predicate p : e.getPostConditions()) {
                List<ActionEntry> list = byEffect.get(p.getFunctor());
                if (list != null) {
                    list.remove(e);
                }
            }
            observers.remove(e);
            version.incrementAndGet();
        }
        for (DatabaseListener l : listeners) {
            l.entryRemoved(e);
        }
        return true;
    }

    /** Removes every entry from {@code source} (a script file or component class); returns them. */
    public List<ActionEntry> removeSource(String source) {
        List<ActionEntry> gone = new ArrayList<>();
        for (ActionEntry e : all) {
            if (e.getSource().equals(source) && remove(e)) {
                gone.add(e);
            }
        }
        return gone;
    }

    /** Every entry, in load order. */
    public List<ActionEntry> getEntries() {
        return new ArrayList<>(all);
    }

    /** Entries named {@code name}, in load order. */
    public List<ActionEntry> getEntries(String name) {
        List<ActionEntry> list = byName.get(name);
        return list == null ? List.of() : new ArrayList<>(list);
    }

    /** Increases with every change, so that callers can cache lookups. */
    public long getVersion() {
        return version.get();
    }

    /**
     * The entry a call {@code name} with {@code arity} arguments resolves to for {@code actor}:
     * the agent's own entries first, then generic ones; an exact number of inputs before one that
     * fills defaults; then the first loaded. Null when none fits.
     */
    public ActionEntry lookup(String name, int arity, String actor) {
        List<ActionEntry> list = byName.get(name);
        if (list == null) {
            return null;
        }
        ActionEntry best = null;
        int bestRank = Integer.MAX_VALUE;
        for (ActionEntry e : list) {
            if (!e.accepts(arity)) {
                continue;
            }
            int rank;
            if (e.getAgent() == null) {
                rank = 2;
            } else if (e.getAgent().equals(actor)) {
                rank = 0;
            } else {
                continue; // another agent's primitive
            }
            if (e.getInputs().size() != arity) {
                rank++;
            }
            if (rank < bestRank) {
                best = e;
                bestRank = rank;
            }
        }
        return best;
    }

    /** True when any entry has this name (whatever its arity or agent). */
    public boolean hasName(String name) {
        List<ActionEntry> list = byName.get(name);
        return list != null && !list.isEmpty();
    }

    /**
     * The actions whose post-conditions (success and always effects, not side effects) unify with
     * {@code goal}, in load order, with the bindings of the unification. The goal's variables and
     * the entry's are kept apart.
     */
    public List<Candidate> candidatesFor(Term goal) {
        List<ActionEntry> list = byEffect.get(goal.getFunctor());
        if (list == null) {
            return List.of();
        }
        List<Candidate> out = new ArrayList<>();
        Term g = goal.untyped();
        for (ActionEntry e : list) {
            for (Predicate p : e.getPostConditions()) {
                Map<Variable, Symbol> b = Unifier.unify(p.untyped(), g);
                if (b != null) {
                    out.add(new Candidate(e, p, b));
                    break;
                }
            }
        }
        out.sort(Comparator.comparingLong(c -> c.entry().getOrder()));
        return out;
    }

    /** The observers, kept up to date with the entries. */
    public ObserverDatabase getObservers() {
        return observers;
    }

    public void addListener(DatabaseListener l) {
        listeners.add(l);
    }

    public void removeListener(DatabaseListener l) {
        listeners.remove(l);
    }

    /** Adds several entries. */
    public void addAll(Collection<? extends ActionEntry> entries) {
        for (ActionEntry e : entries) {
            add(e);
        }
    }
}
