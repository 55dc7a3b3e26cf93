package io.goalmanager.belief;

import java.util.Arrays;

/**
 * A {@code long} array in pages of 256 KiB: one exact-size page while it is small, then whole
 * pages.
 *
 * <p>Why pages: the collector users get by default (G1) puts every array larger than half a heap
 * region (2 MiB with a 6 GiB heap) in regions of its own and rounds it up to whole regions, which
 * made a million facts cost a fifth more heap than the arrays themselves; and an array grown by
 * copying keeps up to half of itself as slack, where a paged one keeps less than a page. A page
 * is never that large, whatever the heap. Reading costs one more load, from the small page table,
 * which stays in cache.
 */
final class LongPages {
    static final int SHIFT = 15;
    static final int PAGE = 1 << SHIFT;
    static final int MASK = PAGE - 1;
    private static final long[][] NO_PAGES = new long[0][];

    private long[][] pages;
    private int capacity;

    /** At least {@code length} zeros (whole pages past one page: see {@link #capacity}). */
    LongPages(int length) {
        this.pages = NO_PAGES;
        grow(length);
    }

    LongPages(LongPages from) {
        this.pages = new long[from.pages.length][];
        for (int i = 0; i < pages.length; i++) {
            pages[i] = from.pages[i].clone();
        }
        this.capacity = from.capacity;
    }

    /** A copy of the first {@code length} entries ({@code length <= capacity}), sized to them. */
    LongPages(LongPages from, int length) {
        this.pages = NO_PAGES;
        grow(length);
        for (int i = 0; i < pages.length && i * PAGE < length; i++) {
            System.arraycopy(from.pages[i], 0, pages[i], 0, Math.min(PAGE, length - i * PAGE));
        }
    }

    /** Entries usable: the length asked for, rounded up to whole pages past one page. */
    int capacity() {
        return capacity;
    }

    /** Makes at least {@code length} entries usable, keeping the contents. */
    void grow(int length) {
        if (length <= capacity) {
            return;
        }
        if (length <= PAGE) {
            pages = new long[][] {pages.length == 0 ? new long[length] : Arrays.copyOf(pages[0], length)};
            capacity = length;
            return;
        }
        int n = (int) ((length + (long) MASK) >>> SHIFT);
        long[][] next = Arrays.copyOf(pages, n);
        if (pages.length == 1 && pages[0].length < PAGE) {
            next[0] = Arrays.copyOf(pages[0], PAGE);
        }
        for (int i = pages.length; i < n; i++) {
            next[i] = new long[PAGE];
        }
        pages = next;
        capacity = n * PAGE;
    }

    long get(int i) {
        return pages[i >>> SHIFT][i & MASK];
    }

    void set(int i, long v) {
        pages[i >>> SHIFT][i & MASK] = v;
    }

    /**
     * The page holding entry {@code i}, to read a run of entries that does not cross a page
     * boundary (a record) at {@code i & MASK}.
     */
    long[] page(int i) {
        return pages[i >>> SHIFT];
    }
}
