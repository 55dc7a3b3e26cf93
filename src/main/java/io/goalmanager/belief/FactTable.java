package io.goalmanager.belief;

import io.goalmanager.fol.Symbol;

import java.util.Arrays;
import java.util.List;

/**
 * The facts of one functor by content: an open-addressing table (linear probing, at most half
 * full) from a fact's {@link FactKey} to its id.
 *
 * <p>Each slot is four {@code long}s: {@code hash << 32 | id + 1}, then the key itself when it fits
 * in 23 bytes (a length byte, the key, zero padding), which it does for the facts robots mostly
 * hold ({@code at(cup3,kitchen)} takes 17). So finding a fact, checking that it is the one asked
 * for, and deleting it all happen in the slot's cache line: at 100,000 facts, where each extra
 * object reached is a cache miss, a separate key array per fact doubled the cost of a change.
 * Longer keys are kept whole beside the table and compared there.
 *
 * <p>Deletion shifts later entries back instead of leaving tombstones, so probe runs stay short
 * however many changes a long-running belief sees.
 */
final class FactTable {
    private static final int W = 4;
    private static final int INLINE = 23;
    private static final long OVERFLOW = 0xFF;
    private static final long LOW = 0xFFFFFFFFL;

    private long[] slots;
    /** Keys longer than {@link #INLINE} bytes, by slot; null until the first. */
    private byte[][] overflow;
    private int bits;
    private int count;

    FactTable() {
        this.bits = 3;
        this.slots = new long[(1 << bits) * W];
    }

    FactTable(FactTable from) {
        this.bits = from.bits;
        this.slots = from.slots.clone();
        this.overflow = from.overflow == null ? null : from.overflow.clone();
        this.count = from.count;
    }

    int size() {
        return count;
    }

    /** The id of the fact with these (canonical) arguments and {@link FactKey#hash}, or -1. */
    int find(List<Symbol> args, int hash) {
        int slot = slotOf(args, hash, null);
        return slot < 0 ? -1 : (int) slots[slot * W] - 1;
    }

    /** Removes the fact with these arguments; returns its id, or -1 when it is not held. */
    int remove(List<Symbol> args, int hash) {
        int slot = slotOf(args, hash, null);
        if (slot < 0) {
            return -1;
        }
        int id = (int) slots[slot * W] - 1;
        delete(slot);
        return id;
    }

    /**
     * Adds a fact under its key unless a fact with that key is held.
     *
     * @return -1 when added, else the id already holding the key
     */
    int add(List<Symbol> args, int hash, byte[] key, int id) {
        int slot = slotOf(args, hash, key);
        if (slot >= 0) {
            return (int) slots[slot * W] - 1;
        }
        if ((count + 1) * 2 > (1 << bits)) {
            grow();
        }
        put(hash, id, key);
        return -1;
    }

    // ------------------------------------------------------------------ slots

    /**
     * The slot holding these arguments, or -1. The probe's key is encoded only when a slot's hash
     * matches (a successful lookup encodes it once; most misses never do).
     */
    private int slotOf(List<Symbol> args, int hash, byte[] key) {
        int mask = (1 << bits) - 1;
        boolean packed = false;
        long k0 = 0;
        long k1 = 0;
        long k2 = 0;
        for (int i = FactKey.home(hash, bits); ; i = (i + 1) & mask) {
            int o = i * W;
            long w = slots[o];
            if (w == 0) {
                return -1;
            }
            if ((int) (w >>> 32) != hash) {
                continue;
            }
            if (!packed) {
                if (key == null) {
                    key = FactKey.encode(args);
                }
                k0 = word(key, 0);
                k1 = word(key, 1);
                k2 = word(key, 2);
                packed = true;
            }
            if (slots[o + 1] == k0 && slots[o + 2] == k1 && slots[o + 3] == k2
                    && (k0 != OVERFLOW || Arrays.equals(overflow[i], key))) {
                return i;
            }
        }
    }

    private void put(int hash, int id, byte[] key) {
        int mask = (1 << bits) - 1;
        int i = FactKey.home(hash, bits);
        while (slots[i * W] != 0) {
            i = (i + 1) & mask;
        }
        int o = i * W;
        slots[o] = ((long) hash << 32) | ((id + 1) & LOW);
        slots[o + 1] = word(key, 0);
        slots[o + 2] = word(key, 1);
        slots[o + 3] = word(key, 2);
        if (key.length > INLINE) {
            if (overflow == null) {
                overflow = new byte[1 << bits][];
            }
            overflow[i] = key;
        }
        count++;
    }

    private void delete(int hole) {
        int mask = (1 << bits) - 1;
        int j = hole;
        while (true) {
            j = (j + 1) & mask;
            long w = slots[j * W];
            if (w == 0) {
                break;
            }
            int home = FactKey.home((int) (w >>> 32), bits);
            if (!FactKey.staysPast(hole, home, j)) {
                System.arraycopy(slots, j * W, slots, hole * W, W);
                if (overflow != null) {
                    overflow[hole] = overflow[j];
                }
                hole = j;
            }
        }
        Arrays.fill(slots, hole * W, hole * W + W, 0L);
        if (overflow != null) {
            overflow[hole] = null;
        }
        count--;
    }

    private void grow() {
        long[] old = slots;
        byte[][] oldOverflow = overflow;
        bits++;
        slots = new long[(1 << bits) * W];
        overflow = oldOverflow == null ? null : new byte[1 << bits][];
        int mask = (1 << bits) - 1;
        for (int s = 0; s < old.length / W; s++) {
            long w = old[s * W];
            if (w == 0) {
                continue;
            }
            int i = FactKey.home((int) (w >>> 32), bits);
            while (slots[i * W] != 0) {
                i = (i + 1) & mask;
            }
            System.arraycopy(old, s * W, slots, i * W, W);
            if (oldOverflow != null) {
                overflow[i] = oldOverflow[s];
            }
        }
    }

    /**
     * Word {@code w} (0-2) of a key's inline form: byte 0 is the length, bytes 1-23 the key, little
     * endian. A key too long to fit is the word {@link #OVERFLOW}, then zeros.
     */
    private static long word(byte[] key, int w) {
        if (key.length > INLINE) {
            return w == 0 ? OVERFLOW : 0;
        }
        int from = w * 8;
        int to = Math.min(from + 8, key.length + 1);
        long v = w == 0 ? key.length : 0;
        for (int p = Math.max(from, 1); p < to; p++) {
            v |= (long) (key[p - 1] & 0xFF) << ((p - from) * 8);
        }
        return v;
    }
}
