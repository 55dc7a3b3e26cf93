package io.goalmanager.belief;

/**
 * The counts of an append-only list whose entries go stale instead of being removed
 * ({@link Bucket}, {@link IdList}): removing a fact writes nothing in the list but a count, and the
 * owner compacts the list when stale entries pile up.
 */
abstract class StaleEntries {
    /** Entries in use, stale ones included. */
    int size;
    /** Entries whose fact is still held. */
    int live;

    /** Entries whose fact is still held. */
    final int live() {
        return live;
    }

    /** Entries in use, stale ones included (the bound of positions). */
    final int span() {
        return size;
    }

    /** An entry's fact went; with {@code last}, that entry was the last one and is dropped. */
    final void removed(boolean last) {
        live--;
        if (last) {
            size--;
        }
    }

    /** True when stale entries outnumber live ones {@code factor} to one in a list worth compacting. */
    final boolean stale(int factor) {
        return size >= 8 && size - live > (long) factor * live;
    }

    /** After a compaction: the first {@code n} entries are the live ones, and all there are. */
    final void compacted(int n) {
        size = n;
        live = n;
    }
}
