package io.goalmanager.belief;

import io.goalmanager.fol.Term;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.locks.Condition;
import java.util.concurrent.locks.ReentrantLock;

/**
 * The Prolog engines of one belief: created on demand up to a maximum, each used by one query at
 * a time. A slow query holds one engine, so the others keep answering; when all are busy a query
 * waits for one within its own time bound. Engines are only made by the belief's threads (no
 * thread of its own).
 */
final class EnginePool {
    private final ReentrantLock lock = new ReentrantLock();
    private final Condition freed = lock.newCondition();
    private final ArrayDeque<PrologEngine> idle = new ArrayDeque<>();
    /** Engines in existence or being made. */
    private int total;
    private boolean closed;

    /**
     * An engine for one query: an idle one, a new one while fewer than {@code max} exist, else the
     * first one freed before {@code deadline} ({@link System#nanoTime()}).
     *
     * @throws BeliefException when none is free in time
     */
    PrologEngine acquire(int max, long deadline, Term what) {
        lock.lock();
        try {
            while (true) {
                if (closed) {
                    throw new IllegalStateException("belief is closed");
                }
                PrologEngine e = idle.pollFirst();
                if (e != null) {
                    return e;
                }
                if (total < max) {
                    total++;
                    break;
                }
                long left = deadline - System.nanoTime();
                if (left <= 0) {
                    throw new BeliefException("query " + what + ": all " + total
                            + " Prolog engines stayed busy until its time bound");
                }
                try {
                    freed.awaitNanos(left);
                } catch (InterruptedException ie) {
                    Thread.currentThread().interrupt();
                    throw new BeliefException("query " + what + ": interrupted while waiting for a Prolog engine");
                }
            }
        } finally {
            lock.unlock();
        }
        // made outside the lock: it takes milliseconds
        try {
            return new PrologEngine();
        } catch (RuntimeException | Error e) {
            discard();
            throw e;
        }
    }

    /** Gives an engine back after a query that ended normally (answers, failure or a Prolog error). */
    void release(PrologEngine e) {
        lock.lock();
        try {
            if (!closed) {
                idle.addFirst(e); // the most recently used first: its caches are warm
            } else {
                total--;
            }
            freed.signal();
        } finally {
            lock.unlock();
        }
    }

    /** Forgets an engine whose state is unknown (a Java error inside tuProlog): a new one replaces it. */
    void discard() {
        lock.lock();
        try {
            total--;
            freed.signal();
        } finally {
            lock.unlock();
        }
    }

    /** The idle engines (for diagnostics: a snapshot). */
    List<PrologEngine> idleEngines() {
        lock.lock();
        try {
            return new ArrayList<>(idle);
        } finally {
            lock.unlock();
        }
    }

    /** Drops the idle engines; engines in use are dropped when their query ends. */
    void close() {
        lock.lock();
        try {
            closed = true;
            total -= idle.size();
            idle.clear();
            freed.signalAll();
        } finally {
            lock.unlock();
        }
    }
}
