package io.goalmanager.execution;

import java.lang.management.GarbageCollectorMXBean;
import java.lang.management.ManagementFactory;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.locks.LockSupport;

/**
 * The scheduler thread of a {@link GoalExecutor} ({@code NAME-ticker}): awake only while tasks wait
 * or turns are taken, it marks workers that compute for a slice as compute-bound, passes turns on
 * and starts spares for waiting tasks. Everything it reads or changes of the pool is guarded by the
 * pool's monitor, as in the pool itself.
 */
final class Ticker {
    private static final long TICKER_IDLE_NANOS = TimeUnit.MILLISECONDS.toNanos(50);

    private final GoalExecutor pool;
    /** The thread, once started (guarded by the pool). */
    Thread thread;
    /** Tasks ended, all workers together, at the ticker's last look (the ticker's own). */
    private long doneSeen;
    private int stalledLooks;
    private long gcSeen;
    /** Workers in a run and not marked compute-bound, at the last look. */
    private int unslicedRunning;
    private final List<GarbageCollectorMXBean> collectors = ManagementFactory.getGarbageCollectorMXBeans();
    volatile boolean parked;

    Ticker(GoalExecutor pool) {
        this.pool = pool;
    }

    /** Starts the thread (guarded by the pool); without memory for it, the next worker tries again. */
    void start() {
        Thread t = new Thread(this::tickLoop, pool.name + "-ticker");
        t.setDaemon(true);
        try {
            t.start();
            thread = t;
        } catch (OutOfMemoryError | InternalError e) {
            // without the ticker compute-bound goals are not sliced; tried again with the next worker
        }
    }

    /** Wakes the ticker from its idle park (a task now waits). */
    void wake() {
        parked = false;
        Thread t = thread;
        if (t != null) {
            LockSupport.unpark(t);
        }
    }

    private void tickLoop() {
        long idleSince = 0;
        while (!pool.closed) {
            try {
                long now = System.nanoTime();
                boolean busy;
                List<Worker> spares;
                synchronized (pool) {
                    spares = tick(now);
                    // also while the turns' holders and the other running workers are more than the
                    // turns: one of those may turn out compute-bound, and must then take turns too
                    busy = !pool.queue.isEmpty() || pool.turnHolders > pool.turns || needsTurns()
                            || pool.turnHolders + unslicedRunning > pool.turns;
                }
                // started without the lock: under load a thread start takes a while
                for (Worker w : spares) {
                    pool.launch(w);
                }
                pool.heldWake.tick();
                if (busy) {
                    idleSince = 0;
                } else if (idleSince == 0) {
                    idleSince = now;
                } else if (now - idleSince >= TICKER_IDLE_NANOS) {
                    parked = true;
                    // re-check after announcing: execute() and awaitTurn() wake us after they change these
                    boolean idle;
                    synchronized (pool) {
                        idle = pool.queue.isEmpty() && !needsTurns() && !pool.closed;
                    }
                    if (idle) {
                        LockSupport.park(pool);
                    }
                    parked = false;
                    idleSince = 0;
                    continue;
                }
                LockSupport.parkNanos(pool, GoalExecutor.TICK_NANOS);
            } catch (Throwable e) {
                // an OutOfMemoryError here must not end the slicing for good
                LockSupport.parkNanos(pool, GoalExecutor.TICK_NANOS);
            }
        }
    }

    /**
     * Whether marked workers wait for a turn or hold none (guarded by the pool): a worker asked
     * to wait that was late to its safe point (no longer counted as a holder) then queues for a
     * turn that only the ticker hands on.
     */
    private boolean needsTurns() {
        return !pool.turnQueue.isEmpty() || pool.sliced > pool.turnHolders;
    }

    /**
     * One look at the workers (guarded by the pool): marks those that have computed for a slice while
     * tasks wait, passes turns on, and reserves spares for the waiting tasks (returned, to be
     * started).
     */
    private List<Worker> tick(long now) {
        if (pool.closed) {
            return List.of();
        }
        int waiting = pool.waiting();
        // the waiting tasks that spares could not take without marking more workers compute-bound
        int toSlice = waiting - pool.spareRoom();
        boolean waitingTurns = !pool.turnQueue.isEmpty() || pool.turnHolders > pool.turns;
        // A worker seems to have run for a slice, but was it computing? Not if the JVM paused for a
        // garbage collection meanwhile (then nothing ran: this look marks no one and counts for
        // nothing). Likely not if tasks ended elsewhere in the meantime (descheduled on a loaded
        // machine): only a pool where no task ended for two looks in a row is stalled; otherwise
        // a worker must run four slices to count as compute-bound.
        long gcMillis = collectionMillis();
        boolean collected = gcMillis != gcSeen;
        gcSeen = gcMillis;
        long done = 0;
        for (int i = 0, n = pool.threads.size(); i < n; i++) {
            done += pool.threads.get(i).done;
        }
        stalledLooks = collected ? 0 : done == doneSeen ? stalledLooks + 1 : 0;
        doneSeen = done;
        boolean stalled = stalledLooks >= 2;
        // Unmarked workers that compute, beside the turns' holders, may be more than the turns even
        // when no task waits (a spare started while the others were marked, which then took the
        // last waiting task): then they are marked too, and take turns with the others.
        int running = 0;
        int computing = 0;
        for (int i = 0, n = pool.threads.size(); i < n; i++) {
            Worker w = pool.threads.get(i);
            long s = w.state;
            if (s != 0 && !w.blocking && (s & Worker.SLICED) == 0) {
                running++;
                if (!collected && computes(w, now, stalled)) {
                    computing++;
                }
            }
        }
        unslicedRunning = running;
        boolean overTurns = computing > 0 && pool.turnHolders + computing > pool.turns;
        for (int i = 0, n = pool.threads.size(); i < n; i++) {
            Worker w = pool.threads.get(i);
            long s = w.state;
            if (s == 0 || w.blocking) {
                continue;
            }
            if ((s & Worker.SLICED) == 0) {
                // compute-bound while tasks wait for a thread, while compute-bound ones wait for a
                // turn (so that every compute-bound task takes turns, not just the first ones), or
                // while more compute than there are turns
                if ((toSlice > 0 || waitingTurns || overTurns) && !collected && computes(w, now, stalled)
                        && GoalExecutor.STATE.compareAndSet(w, s, s | Worker.SLICED)) {
                    toSlice--;
                    pool.sliced++;
                    pool.turnHolders++;
                    w.turnStart = now;
                    waitingTurns |= pool.turnHolders > pool.turns;
                }
            }
        }
        if (waitingTurns) {
            // A holder that cannot be asked (a task that is not Preemptible), or that was asked two
            // slices ago and has not come to a safe point (one long step inside Java, a sleep not
            // announced as blocking), stops counting: its turn goes on to a waiting one, and it
            // waits for a turn of its own once it reaches a safe point.
            for (int i = 0, n = pool.threads.size(); i < n; i++) {
                Worker w = pool.threads.get(i);
                if ((w.state & Worker.SLICED) == 0 || w.waitingTurn || w.overdue) {
                    continue;
                }
                boolean stuck = w.current instanceof GoalThreads.Preemptible
                        ? w.turnRequested && now - w.requestedAt >= 2 * GoalExecutor.SLICE_NANOS
                        : now - w.turnStart >= GoalExecutor.SLICE_NANOS;
                if (stuck) {
                    w.overdue = true;
                    pool.turnHolders--;
                }
            }
            // the compute-bound workers whose turn is over wait for the next one at their next safe point
            int excess = pool.turnHolders - pool.turns;
            int others = pool.turnQueue.size();
            for (int i = 0, n = pool.threads.size(); i < n && (excess > 0 || others > 0); i++) {
                Worker w = pool.threads.get(i);
                if ((w.state & Worker.SLICED) == 0 || w.waitingTurn || w.turnRequested || w.overdue
                        || !(w.current instanceof GoalThreads.Preemptible)) {
                    continue;
                }
                // more running than turns: any of them waits (the just marked ones too), so that the
                // compute-bound threads do not crowd the processors; else those whose turn is over
                if (excess <= 0 && now - w.turnStart < GoalExecutor.SLICE_NANOS) {
                    continue;
                }
                w.turnRequested = true;
                w.requestedAt = now;
                try {
                    ((GoalThreads.Preemptible) w.current).requestSafePoint();
                } catch (RuntimeException e) {
                    w.turnRequested = false;
                    continue;
                }
                if (excess > 0) {
                    excess--;
                } else {
                    others--;
                }
            }
            pool.grantTurns(now);
        }
        List<Worker> spares = List.of();
        int start = waiting > 0 ? Math.min(waiting, pool.spareRoom()) : 0;
        for (int i = 0; i < start; i++) {
            Worker w = pool.reserveWorker();
            if (w == null) {
                break;
            }
            if (spares.isEmpty()) {
                spares = new ArrayList<>(start);
            }
            spares.add(w);
        }
        return spares;
    }

    /**
     * Whether a worker not marked yet has computed for long enough to count as compute-bound. The
     * start read after the state is that run's or a later one's: never too early.
     */
    private static boolean computes(Worker w, long now, boolean stalled) {
        long ran = now - w.started;
        // A worker waiting inside Java (for the belief's lock, say, or a sleep not announced as
        // blocking) is not computing, and a spare would often wait for the same: it counts
        // only after twenty slices, so that such a wait cannot hold the others up for ever.
        return ran >= GoalExecutor.SLICE_NANOS
                && ran >= (w.getState() != Thread.State.RUNNABLE ? 20 * GoalExecutor.SLICE_NANOS
                        : stalled ? GoalExecutor.SLICE_NANOS : 4 * GoalExecutor.SLICE_NANOS);
    }

    /** Milliseconds the JVM spent collecting garbage so far (all collectors). */
    private long collectionMillis() {
        long sum = 0;
        for (int i = 0, n = collectors.size(); i < n; i++) {
            sum += Math.max(0, collectors.get(i).getCollectionTime());
        }
        return sum;
    }
}
