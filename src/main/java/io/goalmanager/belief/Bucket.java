package io.goalmanager.belief;

/**
 * The facts of one argument index entry that holds more than one ({@link ArgIndex}): an
 * append-only list of {@code (order position, id)} pairs, one {@code long} each
 * ({@code pos << 32 | id}), in assertion order, with a count of the entries still live.
 *
 * <p>An entry is live while its fact's record holds its position ({@link FactTable#orderPos}):
 * removing a fact writes nothing here, and telling a live entry from a stale one reads only the
 * record, which a query reads anyway for the fact's key. (Positions alone would need the order
 * list too: a second cache miss per entry at a million facts.) Kept in {@link LongPages}, so a
 * bucket of a million facts is no humongous array.
 */
final class Bucket extends StaleEntries {
    private static final long LOW = 0xFFFFFFFFL;

    private LongPages entries;
    /**
     * The argument index that may change this bucket in place; any other holder (an index copied
     * from it, sharing its buckets) changes a copy ({@link ArgIndex}).
     */
    final Object owner;

    Bucket(Object owner) {
        this.entries = new LongPages(4);
        this.owner = owner;
    }

    /** An independent copy for {@code owner}, sharing {@code from}'s entries copy-on-write. */
    Bucket(Bucket from, Object owner) {
        this.entries = new LongPages(from.entries);
        this.size = from.size;
        this.live = from.live;
        this.owner = owner;
    }

    int pos(int i) {
        return (int) (entries.get(i) >>> 32);
    }

    int id(int i) {
        return (int) entries.get(i);
    }

    /** Appends a live entry. */
    void add(int pos, int id) {
        if (size == entries.capacity()) {
            entries.grow(size + Math.max(4, size >> 1));
        }
        entries.set(size++, ((long) pos << 32) | (id & LOW));
        live++;
    }

    /** Drops the stale entries (those whose record no longer holds their position), keeping the order. */
    void compact(FactTable table) {
        int to = 0;
        for (int from = 0; from < size; from++) {
            long e = entries.get(from);
            if (table.orderPos((int) e) == (int) (e >>> 32)) {
                entries.set(to++, e);
            }
        }
        finish(to);
    }

    /**
     * The order was compacted: position {@code p} becomes {@code r.newPos(p)}, and entries whose
     * position went are dropped.
     */
    void remap(Renumbering r) {
        int to = 0;
        for (int from = 0; from < size; from++) {
            long e = entries.get(from);
            int p = r.newPos((int) (e >>> 32));
            if (p >= 0) {
                entries.set(to++, ((long) p << 32) | (e & LOW));
            }
        }
        finish(to);
    }

    /** All {@code n} entries left are live; lets go of most of the room they no longer need. */
    private void finish(int n) {
        compacted(n);
        int cap = entries.capacity();
        if (cap > 16 && n * 3L < cap) {
            entries = new LongPages(entries, Math.max(4, n + (n >> 1)));
        }
    }
}
