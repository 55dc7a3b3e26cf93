package io.goalmanager.belief;

import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;

import java.util.AbstractCollection;
import java.util.Collection;
import java.util.Iterator;
import java.util.List;
import java.util.NoSuchElementException;
import java.util.concurrent.atomic.AtomicInteger;

/**
 * The ground facts of one functor, in assertion order, indexed by the value of every argument
 * position (so a query with any bound argument reads one bucket instead of every fact).
 *
 * <p>Laid out for few memory accesses per change and no objects per fact: at a million facts
 * almost every access is a cache miss (100-200 ns on the 2-core machines this is measured on),
 * and every object a fact keeps is work for the garbage collector:
 * <ul>
 *   <li>A fact is its key ({@link FactKey}, bytes) in a record of the {@link FactTable}, under a
 *       small int id; no {@link Term} is kept. Queries decode the values they return.</li>
 *   <li>The record also holds the fact's position in the assertion-order list. An entry of that
 *       list, or of an argument bucket, is live while its fact's record holds its position, so a
 *       removal writes only the record: the list entries go stale, and are dropped when stale
 *       entries outnumber live ones ({@link #compact}).</li>
 *   <li>Argument indexes are keyed by value hash ({@link ArgIndex}).</li>
 * </ul>
 * A retract reads the fact's table slot and record and each argument's index word; an assert
 * that follows finds them in cache.
 *
 * <p>Shared copy-on-write between a belief and its copies: {@link #share()} counts holders, and a
 * holder that wants to change a shared index clones it first ({@link FactStore}). A shared index is
 * never changed, so holders with different locks may read it at the same time; reads never
 * change an index (no compaction on read).
 */
final class FunctorIndex {
    private final String name;
    private final int arity;
    private final FactTable table;
    /** Fact ids in assertion order; the entry at {@code p} is live when its fact's record holds {@code p}. */
    private final IdList order;
    /** Per argument position; null below arity 2 (the fact table and order suffice). */
    private final ArgIndex[] byArg;
    private final AtomicInteger holders = new AtomicInteger(1);

    FunctorIndex(String name, int arity) {
        this.name = name;
        this.arity = arity;
        this.byArg = arity < 2 ? null : new ArgIndex[arity];
        if (byArg != null) {
            for (int i = 0; i < arity; i++) {
                byArg[i] = new ArgIndex();
            }
        }
        this.table = new FactTable();
        this.order = new IdList(4);
    }

    private FunctorIndex(FunctorIndex from) {
        this.name = from.name;
        this.arity = from.arity;
        this.table = new FactTable(from.table);
        this.order = new IdList(from.order);
        this.byArg = from.byArg == null ? null : new ArgIndex[arity];
        if (byArg != null) {
            for (int i = 0; i < arity; i++) {
                byArg[i] = new ArgIndex(from.byArg[i]);
            }
        }
    }

    /** True when this is the index of {@code name/arity}. */
    boolean is(String name, int arity) {
        return this.arity == arity && this.name.equals(name);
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
        return table.find(new FactKey.Probe(fact.getArgs())) >= 0;
    }

    /** Adds a canonical ground fact; false when it was already there. */
    boolean add(Term fact) {
        List<Symbol> args = fact.getArgs();
        FactKey.Probe probe = new FactKey.Probe(args);
        int id = table.add(probe);
        if (id < 0) {
            return false;
        }
        int pos = order.add(id);
        table.setOrderPos(id, pos);
        if (byArg != null) {
            for (int i = 0; i < arity; i++) {
                byArg[i].add(probe.argHash(i, args), id, pos, table);
            }
        }
        return true;
    }

    /** Removes a canonical ground fact; false when it was not there. */
    boolean remove(Term fact) {
        List<Symbol> args = fact.getArgs();
        FactKey.Probe probe = new FactKey.Probe(args);
        // the first two argument indexes' home words are read before the table is searched, and
        // tested at once, so that the loads are issued now: at a million facts each of the three
        // is a cache miss, and the CPU then waits for them side by side instead of one after
        // another. (An empty home slot means no held fact has that argument: nothing to remove.)
        long home0 = 0;
        long home1 = 0;
        if (byArg != null) {
            home0 = byArg[0].homeWord(probe.h0);
            home1 = byArg[1].homeWord(probe.h1);
            if (home0 == 0 || home1 == 0) {
                return false;
            }
        }
        int id = table.remove(probe);
        if (id < 0) {
            return false;
        }
        int pos = table.orderPos(id);
        table.free(id);
        // the newest fact going (an assert undone) gives its position back, so that
        // assert-retract cycles do not grow the lists
        boolean newest = pos == order.span() - 1;
        order.removed(newest);
        if (byArg != null) {
            byArg[0].remove(probe.h0, home0, id, pos, newest, table);
            byArg[1].remove(probe.h1, home1, id, pos, newest, table);
            for (int i = 2; i < arity; i++) {
                byArg[i].remove(FactKey.argHash(args.get(i)), id, pos, newest, table);
            }
        }
        if (order.stale(1)) {
            compact();
        }
        return true;
    }

    /**
     * Drops the stale entries of the order and of every bucket, renumbering positions. Reads the
     * records in id order and the lists front to back: no random walk through the facts.
     */
    private void compact() {
        Renumbering r = new Renumbering(order.span());
        for (int id = 0, n = table.idLimit(); id < n; id++) {
            int p = table.orderPos(id);
            if (p >= 0) {
                r.keep(p);
            }
        }
        r.done();
        for (int id = 0, n = table.idLimit(); id < n; id++) {
            int p = table.orderPos(id);
            if (p >= 0) {
                table.setOrderPos(id, r.newPos(p));
            }
        }
        order.compactTo(r);
        if (byArg != null) {
            for (ArgIndex a : byArg) {
                a.remap(r);
            }
        }
    }

    // ------------------------------------------------------------------ reading

    /** The fact with id {@code id}. */
    Term fact(int id) {
        return FactKey.decode(name, arity, table.key(id));
    }

    /** The key of the fact with id {@code id} (read-only). */
    byte[] key(int id) {
        return table.key(id);
    }

    /** Every fact, in assertion order (decoded as iterated). */
    Collection<Term> all() {
        return new Facts(cursor(null));
    }

    /**
     * The facts that can match {@code pattern}: the smallest bucket among its ground arguments, or
     * every fact when no argument is ground. The caller still matches each candidate (a bucket is
     * chosen by hash and may hold facts with another value there).
     */
    Collection<Term> candidates(Term pattern) {
        return new Facts(cursor(pattern));
    }

    /** The ids of {@link #candidates}, in assertion order. A view valid until the index changes. */
    Cursor cursor(Term pattern) {
        if (byArg == null || pattern == null) {
            return new Cursor(this, order, null, -1);
        }
        Bucket best = null;
        List<Symbol> args = pattern.getArgs();
        for (int i = 0; i < arity; i++) {
            Symbol a = args.get(i);
            if (!a.isGround()) {
                continue;
            }
            int found = byArg[i].lookup(FactKey.argHash(a));
            if (found == -1) {
                return new Cursor(this, null, null, -1);
            }
            if (found >= 0) {
                return new Cursor(this, null, null, found);
            }
            Bucket bucket = byArg[i].bucket(found);
            if (best == null || bucket.live() < best.live()) {
                best = bucket;
            }
        }
        return best == null ? new Cursor(this, order, null, -1) : new Cursor(this, null, best, -1);
    }

    /** Walks candidate ids: one id, or the live entries of the order or of a bucket. */
    static final class Cursor {
        private final FunctorIndex idx;
        /** The order (ids), or null. */
        private final IdList list;
        /** A bucket, or null. */
        private final Bucket bucket;
        private final int span;
        private final int live;
        private int single;
        private int at;

        Cursor(FunctorIndex idx, IdList list, Bucket bucket, int single) {
            this.idx = idx;
            this.list = list;
            this.bucket = bucket;
            this.single = single;
            this.span = list != null ? list.span() : bucket != null ? bucket.span() : 0;
            this.live = list != null ? list.live() : bucket != null ? bucket.live() : single >= 0 ? 1 : 0;
        }

        /** How many ids {@link #next} gives in all. */
        int size() {
            return live;
        }

        /** The next candidate's id, or -1 at the end. */
        int next() {
            if (bucket != null) {
                while (at < span) {
                    int i = at++;
                    int id = bucket.id(i);
                    if (idx.table.orderPos(id) == bucket.pos(i)) {
                        return id;
                    }
                }
                return -1;
            }
            if (list == null) {
                int s = single;
                single = -1;
                return s;
            }
            while (at < span) {
                int p = at++;
                int id = list.at(p);
                if (idx.table.orderPos(id) == p) {
                    return id;
                }
            }
            return -1;
        }
    }

    /** The facts of a cursor, decoded as iterated; a view valid until the index changes. */
    private final class Facts extends AbstractCollection<Term> {
        private final Cursor proto;

        Facts(Cursor c) {
            this.proto = c;
        }

        @Override
        public int size() {
            return proto.size();
        }

        @Override
        public Iterator<Term> iterator() {
            Cursor c = new Cursor(proto.idx, proto.list, proto.bucket, proto.single);
            return new Iterator<>() {
                private int next = c.next();

                @Override
                public boolean hasNext() {
                    return next >= 0;
                }

                @Override
                public Term next() {
                    if (next < 0) {
                        throw new NoSuchElementException();
                    }
                    Term t = fact(next);
                    next = c.next();
                    return t;
                }
            };
        }
    }
}
