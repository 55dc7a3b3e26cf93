package io.goalmanager.belief;

import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;

import java.util.AbstractCollection;
import java.util.Arrays;
import java.util.Collection;
import java.util.Collections;
import java.util.Iterator;
import java.util.List;
import java.util.NoSuchElementException;
import java.util.concurrent.atomic.AtomicInteger;

/**
 * The ground facts of one functor, in assertion order, indexed by the value of every argument
 * position (so a query with any bound argument reads one bucket instead of every fact).
 *
 * <p>Laid out for few memory accesses per change: at 100,000 facts almost every access is a cache
 * miss (70-200 ns on the 2-core machines this is measured on, once the working set passes a few
 * MB), and a chain of dependent misses is what makes a plain hash set of terms 3-4x slower at
 * 100,000 facts than at 1,000:
 * <ul>
 *   <li>Each fact gets a small int id. The {@link FactTable} finds it by content, in one slot
 *       that holds its hash, id and (mostly) its whole {@link FactKey}: never the stored term.</li>
 *   <li>{@code rec[id * stride]} holds the fact's position in the assertion-order list and in each
 *       argument bucket, so removing it writes those slots directly.</li>
 *   <li>Argument indexes are keyed by value hash ({@link ArgIndex}), their buckets and the
 *       assertion-order list leave holes on removal ({@link IdList}).</li>
 * </ul>
 *
 * <p>Shared copy-on-write between a belief and its copies: {@link #share()} counts holders, and a
 * holder that wants to change a shared index clones it first ({@link FactStore}). A shared index is
 * never changed, so holders with different locks may read it at the same time; reads never
 * change an index (no compaction on read).
 */
final class FunctorIndex {
    private final int arity;
    /** Ints per fact in {@link #rec}: its position in {@link #order}, then one per indexed argument. */
    private final int stride;

    private final FactTable table;

    // per fact id
    private Term[] terms;
    private int[] rec;
    private int[] freeIds;
    private int freeCount;
    private int nextId;

    private final IdList order;
    /** Per argument position; null below arity 2 (the fact table and order suffice). */
    private final ArgIndex[] byArg;
    private final AtomicInteger holders = new AtomicInteger(1);

    FunctorIndex(int arity) {
        this.arity = arity;
        this.byArg = arity < 2 ? null : new ArgIndex[arity];
        this.stride = 1 + (byArg == null ? 0 : arity);
        if (byArg != null) {
            for (int i = 0; i < arity; i++) {
                byArg[i] = new ArgIndex();
            }
        }
        this.table = new FactTable();
        this.terms = new Term[4];
        this.rec = new int[4 * stride];
        this.freeIds = new int[4];
        this.order = new IdList(4);
    }

    private FunctorIndex(FunctorIndex from) {
        this.arity = from.arity;
        this.stride = from.stride;
        this.table = new FactTable(from.table);
        this.terms = from.terms.clone();
        this.rec = from.rec.clone();
        this.freeIds = from.freeIds.clone();
        this.freeCount = from.freeCount;
        this.nextId = from.nextId;
        this.order = new IdList(from.order);
        this.byArg = from.byArg == null ? null : new ArgIndex[arity];
        if (byArg != null) {
            for (int i = 0; i < arity; i++) {
                byArg[i] = new ArgIndex(from.byArg[i]);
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
        return table.size();
    }

    boolean contains(Term fact) {
        List<Symbol> args = fact.getArgs();
        return table.find(args, FactKey.hash(args)) >= 0;
    }

    /** Every fact, in assertion order. */
    Collection<Term> all() {
        return new Facts(order, terms);
    }

    /** Adds a canonical ground fact; false when it was already there. */
    boolean add(Term fact) {
        List<Symbol> args = fact.getArgs();
        int hash = FactKey.hash(args);
        int id = newId();
        if (table.add(args, hash, FactKey.encode(args), id) >= 0) {
            freeId(id);
            return false;
        }
        terms[id] = fact;
        int base = id * stride;
        rec[base] = order.add(id);
        if (byArg != null) {
            for (int i = 0; i < arity; i++) {
                byArg[i].add(FactKey.argHash(args.get(i)), id, rec, stride, 1 + i);
            }
        }
        return true;
    }

    /** Removes a canonical ground fact; false when it was not there. */
    boolean remove(Term fact) {
        List<Symbol> args = fact.getArgs();
        int id = table.remove(args, FactKey.hash(args));
        if (id < 0) {
            return false;
        }
        int base = id * stride;
        order.remove(rec[base]);
        if (order.sparse()) {
            order.compact(rec, stride, 0);
        }
        if (byArg != null) {
            for (int i = 0; i < arity; i++) {
                byArg[i].remove(FactKey.argHash(args.get(i)), id, rec, stride, 1 + i);
            }
        }
        terms[id] = null;
        freeId(id);
        return true;
    }

    /**
     * The facts that can match {@code pattern}: the smallest bucket among its ground arguments, or
     * every fact when no argument is ground. The caller still matches each candidate (a bucket is
     * chosen by hash and may hold facts with another value there).
     */
    Collection<Term> candidates(Term pattern) {
        if (byArg == null) {
            return all();
        }
        IdList best = null;
        List<Symbol> args = pattern.getArgs();
        for (int i = 0; i < arity; i++) {
            Symbol a = args.get(i);
            if (!a.isGround()) {
                continue;
            }
            int found = byArg[i].lookup(FactKey.argHash(a));
            if (found == -1) {
                return Collections.emptyList();
            }
            if (found >= 0) {
                return Collections.singletonList(terms[found]);
            }
            IdList bucket = byArg[i].bucket(found);
            if (best == null || bucket.live() < best.live()) {
                best = bucket;
            }
        }
        return best == null ? all() : new Facts(best, terms);
    }

    // ------------------------------------------------------------------ ids

    private int newId() {
        if (freeCount > 0) {
            // the id freed last: its record is still in cache after a retract
            return freeIds[--freeCount];
        }
        if (nextId == terms.length) {
            terms = Arrays.copyOf(terms, nextId * 2);
            rec = Arrays.copyOf(rec, nextId * 2 * stride);
        }
        return nextId++;
    }

    private void freeId(int id) {
        if (freeCount == freeIds.length) {
            freeIds = Arrays.copyOf(freeIds, freeCount * 2);
        }
        freeIds[freeCount++] = id;
    }

    /** The live facts of an id list, as terms; a view valid until the index changes. */
    private static final class Facts extends AbstractCollection<Term> {
        private final IdList ids;
        private final Term[] terms;

        Facts(IdList ids, Term[] terms) {
            this.ids = ids;
            this.terms = terms;
        }

        @Override
        public int size() {
            return ids.live();
        }

        @Override
        public Iterator<Term> iterator() {
            return new Iterator<>() {
                private final int span = ids.span();
                private int pos = skip(0);

                private int skip(int from) {
                    while (from < span && ids.at(from) < 0) {
                        from++;
                    }
                    return from;
                }

                @Override
                public boolean hasNext() {
                    return pos < span;
                }

                @Override
                public Term next() {
                    if (pos >= span) {
                        throw new NoSuchElementException();
                    }
                    Term t = terms[ids.at(pos)];
                    pos = skip(pos + 1);
                    return t;
                }
            };
        }
    }
}
