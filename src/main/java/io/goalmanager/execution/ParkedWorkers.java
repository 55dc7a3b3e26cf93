package io.goalmanager.execution;

import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicReference;

/**
 * The idle workers of a {@link GoalExecutor}, newest first: a stack changed by one compare-and-set
 * per push or pop. A worker leaves it either by being claimed ({@link #claimFirst()}, by the thread
 * that hands it a task and wakes it) or by claiming its own entry back ({@link Entry#withdraw()},
 * when it found a task or woke by itself); an entry claimed that way stays in the stack and is
 * dropped by the next push or pop. Every entry is new (never pushed twice), so a pop cannot take an
 * entry that left and came back in between (no ABA). It replaced a {@code ConcurrentLinkedDeque},
 * whose insert and search-and-unlink were a third of the goal threads' samples in the service bench.
 */
final class ParkedWorkers {
    /** One stay of a worker in the stack; claimed at most once (by a waker or by the worker itself). */
    static final class Entry extends AtomicBoolean {
        final Worker worker;
        Entry next;

        Entry(Worker worker) {
            this.worker = worker;
        }

        /** True when this entry was still unclaimed: the worker left the stack without a wake-up owed. */
        boolean withdraw() {
            return compareAndSet(false, true);
        }

        boolean claimed() {
            return get();
        }
    }

    private final AtomicReference<Entry> top = new AtomicReference<>();

    /** Announces {@code w} as parked; the caller parks (after a last look at the queue) until claimed. */
    Entry push(Worker w) {
        Entry e = new Entry(w);
        while (true) {
            Entry t = dropClaimed();
            e.next = t;
            if (top.compareAndSet(t, e)) {
                return e;
            }
        }
    }

    /** The newest parked worker, claimed for the caller (who must unpark it); null when none is parked. */
    Worker claimFirst() {
        while (true) {
            Entry t = top.get();
            if (t == null) {
                return null;
            }
            if (top.compareAndSet(t, t.next) && t.withdraw()) {
                return t.worker;
            }
        }
    }

    /** Parked workers not claimed yet (walks the stack: for the pool's slow paths only). */
    int size() {
        int n = 0;
        for (Entry e = top.get(); e != null; e = e.next) {
            if (!e.claimed()) {
                n++;
            }
        }
        return n;
    }

    /** Pops claimed entries off the top; returns the top left. */
    private Entry dropClaimed() {
        while (true) {
            Entry t = top.get();
            if (t == null || !t.claimed()) {
                return t;
            }
            top.compareAndSet(t, t.next);
        }
    }
}
