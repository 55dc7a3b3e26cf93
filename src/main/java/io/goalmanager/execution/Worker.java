package io.goalmanager.execution;

import org.apache.logging.log4j.LogManager;

import java.util.concurrent.locks.LockSupport;

/**
 * A thread of a {@link GoalExecutor}: takes tasks back to back until the pool lets it end; the
 * pool and its scheduler keep their accounting of it in its fields (guarded by the pool).
 */
final class Worker extends Thread {
    /** Low bit of {@link #state}: marked compute-bound. */
    static final long SLICED = 1;

    final GoalExecutor pool;
    boolean fresh = true;
    /**
     * 0 between tasks; else the run's number shifted left by one, plus {@link #SLICED}. A run
     * starts with each task and again after each blocking step. Written by the worker (the
     * mark also by the ticker, by compare-and-set), read by the ticker.
     */
    volatile long state;
    private long runs;
    /** The task running, and when its run began (both published by the write of {@link #state}). */
    Runnable current;
    long started;
    /** Tasks ended on this worker (written by it, read by the ticker). */
    long done;
    // guarded by pool
    boolean blocking;
    boolean waitingTurn;
    long turnStart;
    long requestedAt;
    /** Asked to wait for a turn and not come to a safe point in time: no longer counted as holding one. */
    boolean overdue;
    volatile boolean turnRequested;
    /** Woken by a held wake-up: when it finds more tasks queued than its own, it wakes the next worker. */
    volatile boolean passOn;

    Worker(GoalExecutor pool, String name) {
        super(null, null, name, pool.stackSize);
        this.pool = pool;
        setDaemon(true);
    }

    /** A new run of the current task (guarded by pool, or before the task starts). */
    void newRun() {
        started = System.nanoTime();
        state = (++runs) << 1;
    }

    @Override
    public void run() {
        try {
            while (true) {
                Runnable task;
                try {
                    task = pool.take(this);
                } catch (VirtualMachineError e) {
                    LockSupport.parkNanos(GoalExecutor.TICK_NANOS); // out of memory in the queue itself: try again
                    continue;
                }
                if (task == null) {
                    return;
                }
                current = task;
                newRun();
                try {
                    task.run();
                } catch (Throwable t) {
                    report(t);
                } finally {
                    pool.endRun(this);
                }
                Thread.interrupted(); // clear a stray interrupt before the next task
            }
        } finally {
            pool.exit(this);
        }
    }

    /** A task must never kill its worker: report (if there is memory for it) and go on. */
    private void report(Throwable t) {
        try {
            LogManager.getLogger(GoalExecutor.class).error("task failed on " + getName(), t);
        } catch (Throwable ignored) {
            // nothing left to report with
        }
    }
}
