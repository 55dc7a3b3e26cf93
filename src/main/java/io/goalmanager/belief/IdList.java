package io.goalmanager.belief;

import java.util.Arrays;

/**
 * An append-only list of ints (fact ids in assertion order, or a bucket's assertion-order
 * positions) with a count of the entries still live. Removing a fact writes nothing here: its
 * entry goes stale, and {@link FunctorIndex} tells live entries from stale ones by the position
 * kept in the fact's record. The owner compacts a list when stale entries pile up.
 */
final class IdList {
    private int[] ids;
    private int size;
    private int live;

    IdList(int capacity) {
        this.ids = new int[Math.max(2, capacity)];
    }

    IdList(IdList from) {
        this.ids = Arrays.copyOf(from.ids, Math.max(2, from.size));
        this.size = from.size;
        this.live = from.live;
    }

    /** Entries whose fact is still held. */
    int live() {
        return live;
    }

    /** Entries in use, stale ones included (the bound of {@link #at}). */
    int span() {
        return size;
    }

    int at(int pos) {
        return ids[pos];
    }

    /** Appends a live entry; returns its position. */
    int add(int v) {
        if (size == ids.length) {
            ids = Arrays.copyOf(ids, size + Math.max(2, size >> 1));
        }
        ids[size] = v;
        live++;
        return size++;
    }

    /** An entry's fact went; with {@code last}, that entry was the last one and is dropped. */
    void removed(boolean last) {
        live--;
        if (last) {
            size--;
        }
    }

    /** True when stale entries outnumber live ones {@code factor} to one in a list worth compacting. */
    boolean stale(int factor) {
        return size >= 8 && size - live > factor * live;
    }

    /**
     * Keeps the entries {@code keep} says are live, in order, each replaced by {@code map} of it
     * (identity when {@code map} is null); shrinks the array when it is mostly empty.
     */
    void retain(java.util.function.IntPredicate keep, int[] map) {
        int to = 0;
        for (int from = 0; from < size; from++) {
            int v = ids[from];
            if (keep.test(v)) {
                ids[to++] = map == null ? v : map[v];
            }
        }
        size = to;
        live = to;
        if (ids.length > 16 && size * 3 < ids.length) {
            ids = Arrays.copyOf(ids, Math.max(2, size + (size >> 1)));
        }
    }

    /** Keeps the positions {@code from}..: each entry {@code i} at position {@code newPos[i]}, dropping those mapped to -1 (order list compaction). */
    void compactTo(int[] newPos) {
        int to = 0;
        for (int from = 0; from < size; from++) {
            if (newPos[from] >= 0) {
                ids[to++] = ids[from];
            }
        }
        size = to;
        live = to;
        if (ids.length > 16 && size * 3 < ids.length) {
            ids = Arrays.copyOf(ids, Math.max(2, size + (size >> 1)));
        }
    }
}
