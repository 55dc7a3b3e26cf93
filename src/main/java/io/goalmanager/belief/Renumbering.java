package io.goalmanager.belief;

/**
 * The positions of an assertion-order list that survive its compaction, and their new numbers
 * (the kept positions numbered in order from 0): a bit per position and a running count per 64
 * positions.
 *
 * <p>Why not an {@code int} per position: a compaction looks up every entry of every bucket, and
 * an array of a million ints (4 MB, a humongous object under G1) is a cache miss per lookup;
 * this is 3/16 of a byte per position (190 KB at a million), which stays in cache.
 */
final class Renumbering {
    private final long[] kept;
    /** Kept positions before each word of {@link #kept}; filled by {@link #done}. */
    private final int[] before;
    private int count;

    /** Positions {@code 0 .. span - 1}, none kept yet. */
    Renumbering(int span) {
        this.kept = new long[(span + 63) >>> 6];
        this.before = new int[kept.length];
    }

    /** Position {@code p} survives. Only before {@link #done}. */
    void keep(int p) {
        kept[p >>> 6] |= 1L << p;
    }

    /** Numbers the kept positions; no {@link #keep} after this. */
    Renumbering done() {
        int n = 0;
        for (int w = 0; w < kept.length; w++) {
            before[w] = n;
            n += Long.bitCount(kept[w]);
        }
        count = n;
        return this;
    }

    /** How many positions survive. */
    int count() {
        return count;
    }

    boolean isKept(int p) {
        return (kept[p >>> 6] & (1L << p)) != 0;
    }

    /** The new number of position {@code p}, or -1 when it goes. */
    int newPos(int p) {
        long w = kept[p >>> 6];
        long bit = 1L << p;
        if ((w & bit) == 0) {
            return -1;
        }
        return before[p >>> 6] + Long.bitCount(w & (bit - 1));
    }
}
