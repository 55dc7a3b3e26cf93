package io.goalmanager.belief;

import java.util.Arrays;

/**
 * An append-only list of ints (a functor's fact ids in assertion order) with a count of the
 * entries still live. Removing a fact writes nothing here: its
 * entry goes stale, and {@link FunctorIndex} tells live entries from stale ones by the position
 * kept in the fact's record. The owner compacts a list when stale entries pile up.
 *
 * <p>Paged like {@link LongPages} (256 KiB pages once past one), so that a list of a million
 * entries is no humongous array for G1 and grows without copying itself. A copy shares the pages
 * copy-on-write, as {@link LongPages} does.
 */
final class IdList extends StaleEntries {
    private static final int SHIFT = 16;
    private static final int PAGE = 1 << SHIFT;
    private static final int MASK = PAGE - 1;

    private int[][] pages;
    private int capacity;
    /** {@code shared[p]}: page {@code p} is also another copy's, to be copied before a write; null while none is. */
    private boolean[] shared;

    IdList(int capacity) {
        this.capacity = Math.max(2, capacity);
        this.pages = new int[][] {new int[this.capacity]};
    }

    /**
     * An independent copy sharing {@code from}'s pages copy-on-write (each side copies a page before
     * it first writes it); {@code from} must not be written meanwhile.
     */
    IdList(IdList from) {
        this.size = from.size;
        this.live = from.live;
        this.pages = from.pages.clone();
        this.capacity = from.capacity;
        boolean[] all = new boolean[pages.length];
        Arrays.fill(all, true);
        this.shared = all;
        from.shared = all.clone();
    }

    int at(int pos) {
        return pages[pos >>> SHIFT][pos & MASK];
    }

    /** Appends a live entry; returns its position. */
    int add(int v) {
        if (size == capacity) {
            grow();
        }
        writablePage(size)[size & MASK] = v;
        live++;
        return size++;
    }

    /** Keeps the entry at each position {@code r} keeps, in order (the order list's compaction). */
    void compactTo(Renumbering r) {
        int to = 0;
        for (int from = 0; from < size; from++) {
            if (r.isKept(from)) {
                writablePage(to)[to & MASK] = at(from);
                to++;
            }
        }
        compacted(to);
        shrink();
    }

    /** The page holding position {@code pos}, to write: a page shared with a copy is copied first. */
    private int[] writablePage(int pos) {
        int p = pos >>> SHIFT;
        boolean[] s = shared;
        if (s != null && s[p]) {
            pages[p] = pages[p].clone();
            s[p] = false;
        }
        return pages[p];
    }

    private void grow() {
        if (capacity < PAGE) {
            int next = (int) Math.min(PAGE, capacity + Math.max(2L, capacity >> 1));
            pages[0] = Arrays.copyOf(pages[0], next);
            capacity = next;
            if (shared != null) {
                shared[0] = false; // a new copy
            }
            return;
        }
        pages = Arrays.copyOf(pages, pages.length + 1);
        pages[pages.length - 1] = new int[PAGE];
        if (shared != null) {
            shared = Arrays.copyOf(shared, pages.length);
        }
        capacity += PAGE;
    }

    /** Lets go of pages (or of most of a lone page) that the entries no longer need. */
    private void shrink() {
        if (capacity > PAGE) {
            int n = Math.max(1, (int) ((size + (long) MASK) >>> SHIFT));
            if (n < pages.length) {
                pages = Arrays.copyOf(pages, n);
                capacity = n * PAGE;
                if (shared != null) {
                    shared = Arrays.copyOf(shared, n);
                }
            }
        } else if (capacity > 16 && size * 3 < capacity) {
            pages[0] = Arrays.copyOf(pages[0], Math.max(2, size + (size >> 1)));
            capacity = pages[0].length;
            if (shared != null) {
                shared[0] = false; // a new copy
            }
        }
    }
}
