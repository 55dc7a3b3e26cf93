package io.goalmanager.belief;

/**
 * The fact store as Prolog queries see it: a copy-on-write copy of a belief's {@link FactStore},
 * shared by the queries that run while the store does not change. Queries read it without the
 * belief's lock; a writer retires it before changing the store, so a write never waits for a
 * query (a functor written while a query still reads the snapshot is cloned once, by
 * {@link FactStore}'s copy-on-write: its page tables, then the pages the writer writes). The last user of a retired snapshot lets go of its
 * indexes, after which the store changes them in place again.
 */
final class StoreSnapshot {
    final FactStore facts;
    /** The belief's store functor generation when the snapshot was taken (new functors need bridges). */
    final long functors;
    /** Guarded by this. */
    private int users;
    private boolean retired;

    StoreSnapshot(FactStore facts, long functors) {
        this.facts = facts;
        this.functors = functors;
    }

    /** One more query reads the snapshot. */
    synchronized void use() {
        users++;
    }

    /** A query is done with it. */
    synchronized void done() {
        if (--users == 0 && retired) {
            facts.release();
        }
    }

    /** The store is about to change: no new query takes this snapshot. */
    synchronized void retire() {
        retired = true;
        if (users == 0) {
            facts.release();
        }
    }
}
