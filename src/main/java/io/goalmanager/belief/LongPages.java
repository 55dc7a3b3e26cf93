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
 *
 * <p>A copy shares the pages copy-on-write ({@link #LongPages(LongPages)}): both sides copy a page
 * before they first write it, so copying a million entries costs the page table, and a write
 * after a copy one page (256 KiB), not the whole array.
 */
final class LongPages {
    static final int SHIFT = 15;
    static final int PAGE = 1 << SHIFT;
    static final int MASK = PAGE - 1;
    private static final long[][] NO_PAGES = new long[0][];

    private long[][] pages;
    private int capacity;
    /** {@code shared[p]}: page {@code p} is also another copy's, to be copied before a write; null while none is. */
    private boolean[] shared;

    /** At least {@code length} zeros (whole pages past one page: see {@link #capacity}). */
    LongPages(int length) {
        this.pages = NO_PAGES;
        grow(length);
    }

    /**
     * An independent copy that shares {@code from}'s pages copy-on-write. {@code from} copies a
     * shared page before it writes it too; it must not be written meanwhile (the caller holds its
     * lock, or it is shared and nobody writes it).
     */
    LongPages(LongPages from) {
        this.pages = from.pages.clone();
        this.capacity = from.capacity;
        boolean[] all = new boolean[pages.length];
        Arrays.fill(all, true);
        this.shared = all;
        from.shared = all.clone();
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
            shared = null; // the one page is a new copy
            return;
        }
        int n = (int) ((length + (long) MASK) >>> SHIFT);
        long[][] next = Arrays.copyOf(pages, n);
        if (shared != null) {
            shared = Arrays.copyOf(shared, n); // the new pages are this copy's own
        }
        if (pages.length == 1 && pages[0].length < PAGE) {
            next[0] = Arrays.copyOf(pages[0], PAGE);
            if (shared != null) {
                shared[0] = false;
            }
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
        writablePage(i)[i & MASK] = v;
    }

    /**
     * The page holding entry {@code i}, to read a run of entries that does not cross a page
     * boundary (a record) at {@code i & MASK}.
     */
    long[] page(int i) {
        return pages[i >>> SHIFT];
    }

    /** As {@link #page}, to write: a page shared with a copy is copied first. */
    long[] writablePage(int i) {
        int p = i >>> SHIFT;
        boolean[] s = shared;
        if (s != null && s[p]) {
            pages[p] = pages[p].clone();
            s[p] = false;
        }
        return pages[p];
    }
}
