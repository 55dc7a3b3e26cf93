package io.goalmanager.goal;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicIntegerFieldUpdater;
import java.util.concurrent.atomic.AtomicReferenceArray;

/**
 * The goals of one Goal Manager by id, in id order, and which ended ones it still keeps. Ids are
 * handed out one after another from 1, so a goal's slot is found by arithmetic in chunks of
 * {@value #CHUNK} slots: per goal one array slot, where a hash map took an entry object and a boxed
 * key (and another box and a queue node for the ended-goals queue), all of them young objects the
 * collector had to trace from the table. Reads take no lock; adding a chunk and forgetting ended
 * goals do.
 */
final class GoalTable {
    private static final int SHIFT = 10;
    private static final int CHUNK = 1 << SHIFT;

    /** One chunk of slots, with how many of its goals were forgotten (at CHUNK it is dropped). */
    private static final class Chunk extends AtomicReferenceArray<Goal> {
        private static final AtomicIntegerFieldUpdater<Chunk> FORGOTTEN =
                AtomicIntegerFieldUpdater.newUpdater(Chunk.class, "forgotten");
        private static final long serialVersionUID = 1L;
        private volatile int forgotten;

        Chunk() {
            super(CHUNK);
        }

        /** Counts one forgotten goal; true when that was the chunk's last one. */
        boolean forgetOne() {
            return FORGOTTEN.incrementAndGet(this) == CHUNK;
        }
    }

    /** The chunks from chunk number {@code base} on (null: dropped), replaced as a whole when it changes. */
    private static final class Directory {
        final long base;
        final Chunk[] chunks;

        Directory(long base, Chunk[] chunks) {
            this.base = base;
            this.chunks = chunks;
        }

        Chunk chunk(long id) {
            long i = ((id - 1) >>> SHIFT) - base;
            return i >= 0 && i < chunks.length ? chunks[(int) i] : null;
        }
    }

    private volatile Directory dir = new Directory(0, new Chunk[4]);

    /**
     * Ended goals' ids in the order they ended, for the retention bound: an object of its own, padded,
     * because the goal threads lock and write it per goal while the submitting thread reads
     * {@link #dir} per goal (in the table's own fields and monitor, that line moved between the cores
     * with every goal).
     */
    private final EndedRing ended = new EndedRing();

    /** The goal with this id, or null (never submitted, or forgotten). */
    Goal get(long id) {
        Chunk c = dir.chunk(id);
        return c == null ? null : c.get(slot(id));
    }

    /** Adds a goal under its (new) id. */
    void put(Goal g) {
        long id = g.getId();
        Chunk c = dir.chunk(id);
        if (c == null) {
            c = addChunk(id);
        }
        c.set(slot(id), g);
    }

    /** Ids start at 1: id 1 is slot 0 of chunk 0. */
    private static int slot(long id) {
        return (int) ((id - 1) & (CHUNK - 1));
    }

    private synchronized Chunk addChunk(long id) {
        Directory d = dir;
        Chunk c = d.chunk(id);
        if (c != null) {
            return c;
        }
        long n = (id - 1) >>> SHIFT;
        long base = d.base;
        Chunk[] chunks = d.chunks;
        if (n - base >= chunks.length) {
            // drop the dropped chunks at the front, then grow if that did not make room
            int lead = 0;
            while (lead < chunks.length && chunks[lead] == null) {
                lead++;
            }
            long newBase = lead == chunks.length ? n : base + lead;
            int need = (int) (n - newBase) + 1;
            Chunk[] next = new Chunk[Math.max(chunks.length, Integer.highestOneBit(need) << 1)];
            if (lead < chunks.length) {
                System.arraycopy(chunks, lead, next, 0, chunks.length - lead);
            }
            base = newBase;
            chunks = next;
        } else {
            chunks = chunks.clone();
        }
        c = new Chunk();
        chunks[(int) (n - base)] = c;
        dir = new Directory(base, chunks);
        return c;
    }

    /**
     * Notes that goal {@code id} ended and forgets the oldest ended goal when more than
     * {@code retention} are kept (goals that have not ended are always kept).
     */
    void ended(long id, int retention) {
        long forget = ended.add(id, retention);
        if (forget > 0) {
            forget(forget);
        }
    }

    private void forget(long id) {
        Chunk c = dir.chunk(id);
        if (c == null) {
            return;
        }
        c.set(slot(id), null);
        if (c.forgetOne()) {
            dropChunk(id);
        }
    }

    private synchronized void dropChunk(long id) {
        Directory d = dir;
        long i = ((id - 1) >>> SHIFT) - d.base;
        if (i >= 0 && i < d.chunks.length) {
            Chunk[] chunks = d.chunks.clone();
            chunks[(int) i] = null;
            dir = new Directory(d.base, chunks);
        }
    }

    /** The ids of ended goals in the order they ended, at most {@code retention} of them. */
    private static final class EndedRing extends EndedRingFields {
        @SuppressWarnings("unused")
        private long q0, q1, q2, q3, q4, q5, q6, q7;

        /** Adds {@code id}; returns the oldest id when more than {@code retention} are kept now (it leaves), else -1. */
        synchronized long add(long id, int retention) {
            if (count == ids.length) {
                long[] next = new long[ids.length * 2];
                for (int i = 0; i < count; i++) {
                    next[i] = ids[(head + i) % ids.length];
                }
                ids = next;
                head = 0;
            }
            ids[(head + count) % ids.length] = id;
            count++;
            long forget = -1;
            if (count > retention) {
                forget = ids[head];
                head = (head + 1) % ids.length;
                count--;
            }
            return forget;
        }
    }

    /** Padding, then the ring's fields (guarded by the ring). */
    private abstract static class EndedRingFields {
        @SuppressWarnings("unused")
        private long p0, p1, p2, p3, p4, p5, p6, p7;
        long[] ids = new long[64];
        int head;
        int count;
    }

    /** Every goal kept, in id order (= submission order). */
    List<Goal> all() {
        Directory d = dir;
        List<Goal> out = new ArrayList<>();
        for (Chunk c : d.chunks) {
            if (c != null) {
                for (int i = 0; i < CHUNK; i++) {
                    Goal g = c.get(i);
                    if (g != null) {
                        out.add(g);
                    }
                }
            }
        }
        return out;
    }
}
