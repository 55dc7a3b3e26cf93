package io.goalmanager.belief;

import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;

import java.util.Collection;
import java.util.Collections;
import java.util.HashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.atomic.AtomicInteger;

/**
 * The ground facts of one functor, in assertion order, indexed by the value of every argument
 * position (so a query with any bound argument reads one bucket instead of every fact).
 *
 * <p>An index bucket holds a single fact directly, or a set when several facts share the value:
 * most keys (object names) are unique, and a bare reference is far cheaper than a set.
 *
 * <p>Shared copy-on-write between a belief and its copies: {@link #share()} counts holders, and a
 * holder that wants to change a shared index clones it first ({@link FactStore}). A shared index is
 * never changed, so holders with different locks may read it at the same time.
 */
final class FunctorIndex {
    private final int arity;
    private final LinkedHashSet<Term> facts;
    /** Per argument position: value -> Term or LinkedHashSet of Terms. Null below arity 2 (the fact set suffices). */
    private final HashMap<Symbol, Object>[] byArg;
    private final AtomicInteger holders = new AtomicInteger(1);

    @SuppressWarnings("unchecked")
    FunctorIndex(int arity) {
        this.arity = arity;
        this.facts = new LinkedHashSet<>();
        this.byArg = arity < 2 ? null : new HashMap[arity];
        if (byArg != null) {
            for (int i = 0; i < arity; i++) {
                byArg[i] = new HashMap<>();
            }
        }
    }

    @SuppressWarnings("unchecked")
    private FunctorIndex(FunctorIndex from) {
        this.arity = from.arity;
        this.facts = new LinkedHashSet<>(from.facts);
        this.byArg = from.byArg == null ? null : new HashMap[arity];
        if (byArg != null) {
            for (int i = 0; i < arity; i++) {
                HashMap<Symbol, Object> m = new HashMap<>(from.byArg[i]);
                m.replaceAll((k, v) -> v instanceof Term ? v : new LinkedHashSet<>((Set<Term>) v));
                byArg[i] = m;
            }
        }
    }

    /** A private, writable clone. */
    FunctorIndex cloneIndex() {
        return new FunctorIndex(this);
    }

    /** One more holder (a copy of the belief). */
    void share() {
        holders.incrementAndGet();
    }

    /** A holder lets go (it cloned the index, or its belief was closed). */
    void release() {
        holders.decrementAndGet();
    }

    boolean isShared() {
        return holders.get() > 1;
    }

    int size() {
        return facts.size();
    }

    boolean contains(Term fact) {
        return facts.contains(fact);
    }

    Set<Term> all() {
        return facts;
    }

    boolean add(Term fact) {
        if (!facts.add(fact)) {
            return false;
        }
        if (byArg != null) {
            List<Symbol> args = fact.getArgs();
            for (int i = 0; i < arity; i++) {
                index(byArg[i], args.get(i), fact);
            }
        }
        return true;
    }

    boolean remove(Term fact) {
        if (!facts.remove(fact)) {
            return false;
        }
        if (byArg != null) {
            List<Symbol> args = fact.getArgs();
            for (int i = 0; i < arity; i++) {
                unindex(byArg[i], args.get(i), fact);
            }
        }
        return true;
    }

    @SuppressWarnings("unchecked")
    private static void index(Map<Symbol, Object> m, Symbol key, Term fact) {
        Object cur = m.get(key);
        if (cur == null) {
            m.put(key, fact);
        } else if (cur instanceof Term) {
            LinkedHashSet<Term> s = new LinkedHashSet<>(4);
            s.add((Term) cur);
            s.add(fact);
            m.put(key, s);
        } else {
            ((Set<Term>) cur).add(fact);
        }
    }

    @SuppressWarnings("unchecked")
    private static void unindex(Map<Symbol, Object> m, Symbol key, Term fact) {
        Object cur = m.get(key);
        if (cur instanceof Term) {
            m.remove(key);
        } else if (cur != null) {
            Set<Term> s = (Set<Term>) cur;
            s.remove(fact);
            if (s.size() == 1) {
                m.put(key, s.iterator().next());
            } else if (s.isEmpty()) {
                m.remove(key);
            }
        }
    }

    /**
     * The facts that can match {@code pattern}: the smallest bucket among its ground arguments, or
     * every fact when no argument is ground. The caller still matches each candidate.
     */
    @SuppressWarnings("unchecked")
    Collection<Term> candidates(Term pattern) {
        if (byArg == null) {
            return facts;
        }
        Object best = null;
        int bestSize = Integer.MAX_VALUE;
        List<Symbol> args = pattern.getArgs();
        for (int i = 0; i < arity; i++) {
            Symbol a = args.get(i);
            if (!a.isGround()) {
                continue;
            }
            Object b = byArg[i].get(a);
            if (b == null) {
                return Collections.emptyList();
            }
            int size = b instanceof Term ? 1 : ((Set<Term>) b).size();
            if (size < bestSize) {
                best = b;
                bestSize = size;
            }
        }
        if (best == null) {
            return facts;
        }
        return best instanceof Term ? Collections.singletonList((Term) best) : (Set<Term>) best;
    }
}
