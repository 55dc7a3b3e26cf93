package io.goalmanager.belief;

import java.util.Arrays;

/**
 * Fact ids in the order they were added, where a removal leaves a hole ({@code -1}) instead of
 * shifting the rest: removing is one write at a position the caller remembers, and the order
 * (Prolog's clause order) survives. When holes outnumber ids the list is compacted and the
 * callers' remembered positions are rewritten.
 */
final class IdList {
    private static final int HOLE = -1;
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

    /** Ids held (not counting holes). */
    int live() {
        return live;
    }

    /** Positions in use, holes included (the bound of {@link #at}). */
    int span() {
        return size;
    }

    /** The id at a position, or -1 for a hole. */
    int at(int pos) {
        return ids[pos];
    }

    /** Appends an id; returns its position. */
    int add(int id) {
        if (size == ids.length) {
            ids = Arrays.copyOf(ids, size * 2);
        }
        ids[size] = id;
        live++;
        return size++;
    }

    /** Removes the id at a position (one the list gave out and that still holds it). */
    void remove(int pos) {
        ids[pos] = HOLE;
        live--;
        if (pos == size - 1) {
            // the newest went: trim trailing holes so a retract-then-assert of it does not grow the list
            while (size > 0 && ids[size - 1] == HOLE) {
                size--;
            }
        }
    }

    /** True when holes are at least half of a list worth compacting. */
    boolean sparse() {
        return size >= 8 && live * 2 <= size;
    }

    /**
     * Closes the holes, keeping the order, and records each id's new position in
     * {@code positions[id * stride + offset]}. Shrinks the backing array when it is mostly empty.
     */
    void compact(int[] positions, int stride, int offset) {
        int to = 0;
        for (int from = 0; from < size; from++) {
            int id = ids[from];
            if (id != HOLE) {
                ids[to] = id;
                positions[id * stride + offset] = to;
                to++;
            }
        }
        size = to;
        if (ids.length > 64 && size * 4 < ids.length) {
            ids = Arrays.copyOf(ids, Math.max(2, size * 2));
        }
    }
}
