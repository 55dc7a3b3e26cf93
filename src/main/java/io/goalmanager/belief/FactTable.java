package io.goalmanager.belief;

import java.util.Arrays;

/**
 * The facts of one functor: a record per fact id, and an open-addressing table (linear probing, at
 * most three quarters full) from a fact's key to its id.
 *
 * <p>A record is four {@code long}s in one array (struct of arrays would put each field in a cache
 * line of its own): the key's three words ({@link FactKey.Probe}), then the fact's position in
 * its functor's assertion order (low half; -1 for a free id) and its hash (high half). A key
 * longer than 24 bytes is kept whole beside the records, by id. A table slot is one {@code long},
 * {@code hash << 32 | id + 1}: eight to a cache line, so a probe run rarely leaves its first line,
 * and a record is read only when the 32-bit hash matches. Finding a fact reads its slot and its
 * record; nothing else.
 *
 * <p>Deletion shifts later entries back instead of leaving tombstones, so probe runs stay short
 * however many changes a long-running belief sees. Tables grow by half, not double, and both
 * tables and records are {@link LongPages}: a million facts leave less than a page of records as
 * slack, and no array the collector must treat as humongous.
 */
final class FactTable {
    /** Longs per record. */
    static final int REC = 4;
    private static final long LOW = 0xFFFFFFFFL;

    private LongPages slots;
    private int count;

    private LongPages rec;
    /** Keys longer than {@link FactKey#INLINE} bytes, by id; null until the first. */
    private byte[][] longKeys;
    private int[] freeIds;
    private int freeCount;
    private int nextId;

    FactTable() {
        this.slots = new LongPages(8);
        this.rec = new LongPages(4 * REC);
        this.freeIds = new int[4];
    }

    /** An independent copy, sharing the slots and records copy-on-write ({@link LongPages}). */
    FactTable(FactTable from) {
        this.slots = new LongPages(from.slots);
        this.count = from.count;
        this.rec = new LongPages(from.rec);
        this.longKeys = from.longKeys == null ? null : Arrays.copyOf(from.longKeys, rec.capacity() / REC);
        this.freeIds = Arrays.copyOf(from.freeIds, Math.max(4, from.freeCount));
        this.freeCount = from.freeCount;
        this.nextId = from.nextId;
    }

    int size() {
        return count;
    }

    /** One more than the largest id ever given out: ids are {@code 0 .. idLimit() - 1}. */
    int idLimit() {
        return nextId;
    }

    // ------------------------------------------------------------------ by content

    /** The id of the fact with this key, or -1. */
    int find(FactKey.Probe p) {
        int slot = slotOf(p);
        return slot < 0 ? -1 : (int) slots.get(slot) - 1;
    }

    /** Adds a fact under its key; returns its new id, or -1 when a fact with that key is held. */
    int add(FactKey.Probe p) {
        if (slotOf(p) >= 0) {
            return -1;
        }
        if ((count + 1) * 4L > slots.capacity() * 3L) {
            grow();
        }
        int id = newId();
        int r = id * REC;
        long[] page = rec.writablePage(r);
        int o = r & LongPages.MASK;
        page[o] = p.w0;
        page[o + 1] = p.w1;
        page[o + 2] = p.w2;
        page[o + 3] = ((long) p.hash << 32) | LOW;
        if (p.isLong()) {
            if (longKeys == null) {
                longKeys = new byte[rec.capacity() / REC][];
            }
            longKeys[id] = p.bytes;
        }
        int cap = slots.capacity();
        int i = FactKey.home(p.hash, cap);
        while (slots.get(i) != 0) {
            i = i + 1 == cap ? 0 : i + 1;
        }
        slots.set(i, ((long) p.hash << 32) | (id + 1));
        count++;
        return id;
    }

    /**
     * Removes the fact with this key from the table; returns its id, or -1 when it is not held.
     * The id's record stays readable until {@link #free}.
     */
    int remove(FactKey.Probe p) {
        int slot = slotOf(p);
        if (slot < 0) {
            return -1;
        }
        int id = (int) slots.get(slot) - 1;
        delete(slot);
        return id;
    }

    /** Gives back the id of a fact {@link #remove}d: its record is free (position -1) for the next fact. */
    void free(int id) {
        int r = id * REC + 3;
        rec.set(r, rec.get(r) | LOW);
        if (longKeys != null) {
            longKeys[id] = null;
        }
        if (freeCount == freeIds.length) {
            freeIds = Arrays.copyOf(freeIds, freeCount * 2);
        }
        freeIds[freeCount++] = id;
    }

    // ------------------------------------------------------------------ by id

    /** The fact's position in its functor's assertion order; -1 for a free id. */
    int orderPos(int id) {
        return (int) rec.get(id * REC + 3);
    }

    void setOrderPos(int id, int pos) {
        int r = id * REC + 3;
        rec.set(r, (rec.get(r) & ~LOW) | (pos & LOW));
    }

    /** The fact's key as bytes (read-only; an inline key is padded with zeros to 24 bytes). */
    byte[] key(int id) {
        int r = id * REC;
        long[] page = rec.page(r);
        int o = r & LongPages.MASK;
        if (page[o] == FactKey.OVERFLOW) {
            return longKeys[id];
        }
        byte[] out = new byte[FactKey.INLINE];
        for (int w = 0; w < 3; w++) {
            long v = page[o + w];
            for (int b = 0; b < 8; b++) {
                out[w * 8 + b] = (byte) (v >>> (b * 8));
            }
        }
        return out;
    }

    // ------------------------------------------------------------------ slots

    /** The slot holding this key, or -1; a record is read only for a slot whose hash matches. */
    private int slotOf(FactKey.Probe p) {
        int cap = slots.capacity();
        int hash = p.hash;
        // at most cap probes: a table is at most three quarters full, so only a question read
        // without a lock, seeing a change half made, could otherwise go round for ever
        for (int i = FactKey.home(hash, cap), n = 0; n < cap; i = i + 1 == cap ? 0 : i + 1, n++) {
            long w = slots.get(i);
            if (w == 0) {
                return -1;
            }
            if ((int) (w >>> 32) != hash) {
                continue;
            }
            int id = (int) w - 1;
            int r = id * REC;
            long[] page = rec.page(r);
            int o = r & LongPages.MASK;
            if (page[o] == p.w0 && page[o + 1] == p.w1 && page[o + 2] == p.w2
                    && (p.bytes == null || Arrays.equals(longKeys[id], p.bytes))) {
                return i;
            }
        }
        return -1;
    }

    private void delete(int hole) {
        int cap = slots.capacity();
        int j = hole;
        while (true) {
            j = j + 1 == cap ? 0 : j + 1;
            long w = slots.get(j);
            if (w == 0) {
                break;
            }
            int home = FactKey.home((int) (w >>> 32), cap);
            if (!FactKey.staysPast(hole, home, j)) {
                slots.set(hole, w);
                hole = j;
            }
        }
        slots.set(hole, 0);
        count--;
    }

    /**
     * Below this many slots a table grows by two of its steps at once (2.25x): a functor that
     * gains thousands of facts in a burst (10,000 goals' effects) then moves each fact about once
     * instead of twice, and from here on the capacities are those of single steps, so a large
     * table's slack is as before.
     */
    private static final int DOUBLE_STEP_BELOW = 1 << 16;

    private static int next(int cap) {
        return cap + (cap >> 1);
    }

    private void grow() {
        LongPages old = slots;
        int oldCap = old.capacity();
        int newCap = next(oldCap);
        if (newCap < DOUBLE_STEP_BELOW) {
            newCap = next(newCap);
        }
        slots = new LongPages(newCap);
        int cap = slots.capacity();
        for (int s = 0; s < oldCap; s++) {
            long w = old.get(s);
            if (w == 0) {
                continue;
            }
            int i = FactKey.home((int) (w >>> 32), cap);
            while (slots.get(i) != 0) {
                i = i + 1 == cap ? 0 : i + 1;
            }
            slots.set(i, w);
        }
    }

    private int newId() {
        if (freeCount > 0) {
            // the id freed last: its record is still in cache after a retract
            return freeIds[--freeCount];
        }
        if ((nextId + 1) * REC > rec.capacity()) {
            // by half while one page holds them, then a page at a time
            int ids = rec.capacity() / REC;
            int grown = next(ids);
            if (grown < DOUBLE_STEP_BELOW) {
                grown = next(grown);
            }
            long more = Math.max(4, grown) * (long) REC;
            rec.grow(more <= LongPages.PAGE ? (int) more : Math.max(LongPages.PAGE, (nextId + 1) * REC));
            if (longKeys != null) {
                longKeys = Arrays.copyOf(longKeys, rec.capacity() / REC);
            }
        }
        return nextId++;
    }
}
