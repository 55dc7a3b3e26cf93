package io.goalmanager.belief;

import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;

/**
 * The ground facts of a belief, kept outside Prolog: a {@link FunctorIndex} per functor.
 *
 * <p>Why not in tuProlog: its clause list makes retract linear in the number of clauses (quadratic
 * over a run) and a query with an unbound first argument scans every clause. Here assert and retract
 * are a few hash operations and a query reads the smallest index bucket of its bound arguments.
 *
 * <p>Not thread-safe: {@link PrologBelief} guards it with its read-write lock, except for
 * {@link #holdsGround}, which it also calls with no lock and keeps the answer only when no change
 * overlapped (a {@link ChangeLock} count): that path must end, whatever half-made change it meets,
 * so it finds indexes in a {@link ConcurrentHashMap} (whose lookups never loop while a writer
 * changes it, where a {@code HashMap}'s tree bin, made by names that collide, might) and probes a
 * table for at most its size. {@link #copy()} is
 * copy-on-write per functor, so copying a belief for simulation costs O(functors), and the first
 * change of a functor on either side clones just that functor's index.
 */
final class FactStore {
    private final LinkedHashMap<Functor, FunctorIndex> byFunctor;
    /** The same entries as {@link #byFunctor}, for lookups that may run beside a change. */
    private final ConcurrentHashMap<Functor, FunctorIndex> lookup;
    private int size;
    /**
     * The index last found or made, always the one {@link #byFunctor} holds for its functor (or
     * null): consecutive changes and questions mostly name one functor, and finding it here
     * costs no {@link Functor} and no map lookup. Written only under the belief's write lock
     * (changes), read under either lock.
     */
    private FunctorIndex last;

    FactStore() {
        this.byFunctor = new LinkedHashMap<>();
        this.lookup = new ConcurrentHashMap<>();
    }

    private FactStore(LinkedHashMap<Functor, FunctorIndex> byFunctor, int size) {
        this.byFunctor = byFunctor;
        this.lookup = new ConcurrentHashMap<>(byFunctor);
        this.size = size;
    }

    int size() {
        return size;
    }

    /** True when at least one fact of this functor is held. */
    boolean hasFunctor(Functor f) {
        return byFunctor.containsKey(f);
    }

    /** Functors with at least one fact. */
    int functorCount() {
        return byFunctor.size();
    }

    Set<Functor> functors() {
        return byFunctor.keySet();
    }

    /** Adds a canonical ground fact; false when it was already there. */
    boolean add(Term fact) {
        FunctorIndex idx = index(fact);
        if (idx == null) {
            Functor f = Functor.of(fact);
            idx = new FunctorIndex(f.name(), f.arity());
            byFunctor.put(f, idx);
            lookup.put(f, idx);
        } else if (idx.isShared()) {
            if (idx.contains(fact)) {
                return false;
            }
            idx = writable(Functor.of(fact), idx);
        }
        last = idx;
        // one lookup in the (large) fact set when the index is our own: add says whether it was new
        if (!idx.add(fact)) {
            return false;
        }
        size++;
        return true;
    }

    /** Removes a canonical ground fact; false when it was not there. */
    boolean remove(Term fact) {
        FunctorIndex idx = index(fact);
        if (idx == null) {
            return false;
        }
        if (idx.isShared()) {
            if (!idx.contains(fact)) {
                return false;
            }
            idx = writable(Functor.of(fact), idx);
        }
        last = idx;
        if (!idx.remove(fact)) {
            return false;
        }
        size--;
        if (idx.size() == 0) {
            Functor f = Functor.of(fact);
            byFunctor.remove(f);
            lookup.remove(f);
            last = null;
        }
        return true;
    }

    /** The index of the term's functor, or null (read under a lock). */
    FunctorIndex indexOf(Term term) {
        return index(term);
    }

    /** The index of the fact's functor, or null. */
    private FunctorIndex index(Term fact) {
        return index(fact, null);
    }

    /** The index of {@code fact}'s functor, {@code f} when the caller has it (else made here only if needed). */
    private FunctorIndex index(Term fact, Functor f) {
        FunctorIndex l = last;
        if (l != null && l.is(fact.getName(), fact.size())) {
            return l;
        }
        return lookup.get(f != null ? f : Functor.of(fact));
    }

    /** Removes every fact matching the pattern; returns them in the order they were held. */
    List<Term> removeMatching(Pattern p) {
        List<Term> gone = matching(p);
        for (Term t : gone) {
            remove(t);
        }
        return gone;
    }

    boolean contains(Term fact) {
        FunctorIndex idx = index(fact);
        return idx != null && idx.contains(fact);
    }

    /** The facts matching the pattern, in assertion order within the bucket read. */
    List<Term> matching(Pattern p) {
        Term q = p.term();
        FunctorIndex idx = index(p.term());
        if (idx == null) {
            return new ArrayList<>(0);
        }
        if (q.isGround()) {
            List<Term> one = new ArrayList<>(1);
            if (idx.contains(q)) {
                one.add(q);
            }
            return one;
        }
        FunctorIndex.Cursor c = idx.cursor(q);
        KeyPattern k = new KeyPattern(p);
        List<Term> out = new ArrayList<>(Math.min(c.size(), 16));
        Symbol[] values = new Symbol[p.slotCount()];
        for (int id = c.next(); id >= 0; id = c.next()) {
            byte[] key = idx.key(id);
            if (k.match(key, values)) {
                out.add(FactKey.decode(q.getName(), q.size(), key));
            }
        }
        return out;
    }

    /** Whether the ground fact {@code q} of functor {@code f} is held: 1 or 0; -1 when no fact of {@code f} is. */
    int holdsGround(Functor f, Term q) {
        FunctorIndex idx = index(q, f);
        if (idx == null) {
            return -1;
        }
        return idx.contains(q) ? 1 : 0;
    }

    /** True when some fact matches the pattern (stops at the first). */
    boolean holds(Pattern p) {
        Term q = p.term();
        FunctorIndex idx = index(p.term());
        if (idx == null) {
            return false;
        }
        if (q.isGround()) {
            return idx.contains(q);
        }
        FunctorIndex.Cursor c = idx.cursor(q);
        KeyPattern k = new KeyPattern(p);
        Symbol[] values = new Symbol[p.slotCount()];
        for (int id = c.next(); id >= 0; id = c.next()) {
            if (k.match(idx.key(id), values)) {
                return true;
            }
        }
        return false;
    }

    /** A snapshot of every fact, functor by functor in first-assertion order. */
    Set<Term> snapshot() {
        Set<Term> out = new LinkedHashSet<>(size * 4 / 3 + 1);
        for (FunctorIndex idx : byFunctor.values()) {
            out.addAll(idx.all());
        }
        return out;
    }

    /** A copy sharing every functor index copy-on-write. */
    FactStore copy() {
        for (FunctorIndex idx : byFunctor.values()) {
            idx.share();
        }
        return new FactStore(new LinkedHashMap<>(byFunctor), size);
    }

    /** Lets go of the shared indexes (so the other holders may change them in place again). */
    void release() {
        for (FunctorIndex idx : byFunctor.values()) {
            idx.release();
        }
        byFunctor.clear();
        lookup.clear();
        size = 0;
        last = null;
    }

    /** The index of {@code f}, cloned first when another belief still holds it. */
    private FunctorIndex writable(Functor f, FunctorIndex idx) {
        if (!idx.isShared()) {
            return idx;
        }
        FunctorIndex own = idx.cloneIndex();
        byFunctor.put(f, own);
        lookup.put(f, own);
        idx.release();
        return own;
    }
}
