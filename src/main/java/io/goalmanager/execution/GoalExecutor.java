package io.goalmanager.execution;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Executor;
import java.util.concurrent.RejectedExecutionException;
import java.util.concurrent.TimeUnit;

/**
 * The threads goals and async blocks run on: a few core workers that take tasks back to back
 * (cheap for many short goals), plus spare workers started while tasks wait and workers are
 * blocked (sleeping, joining, waiting for a lock or a primitive), so that 2,000 sleeping goals
 * do not queue behind each other. Spare workers end after a short idle time. Threads are named
 * {@code NAME-N}, have a large stack (deep recursion in scripts), and all end on {@link #close()}.
 */
public final class GoalExecutor implements Executor, AutoCloseable {
    private static final long SPARE_IDLE_MILLIS = 2_000;

    private final String name;
    private final int coreWorkers;
    private final int maxWorkers;
    private final long stackSize;
    private final ArrayDeque<Runnable> queue = new ArrayDeque<>();
    private final List<Thread> threads = new ArrayList<>();
    private int workers;
    private int idle;
    private int blocked;
    private int starting; // started workers that have not asked for a task yet
    private int serial;
    private boolean closed;

    /**
     * @param name        thread name prefix
     * @param coreWorkers workers kept even when idle
     * @param maxWorkers  upper bound of workers (core plus spares)
     * @param stackSize   bytes of stack per worker
     */
    public GoalExecutor(String name, int coreWorkers, int maxWorkers, long stackSize) {
        this.name = name;
        this.coreWorkers = Math.max(1, coreWorkers);
        this.maxWorkers = Math.max(this.coreWorkers, maxWorkers);
        this.stackSize = stackSize;
    }

    @Override
    public void execute(Runnable task) {
        synchronized (this) {
            if (closed) {
                throw new RejectedExecutionException(name + " is closed");
            }
            queue.addLast(task);
            if (idle + starting > queue.size() - 1) {
                notify();
                return;
            }
            if (workers - blocked < coreWorkers && workers < maxWorkers) {
                startWorker(); // too few runnable workers: the others are blocked
            } else {
                notify();
            }
        }
    }

    /**
     * Tells the pool that the calling worker is about to block; a spare worker takes waiting tasks
     * meanwhile. Must be paired with {@link #endBlocking()}. A no-op on other threads.
     */
    public void beginBlocking() {
        if (!(Thread.currentThread() instanceof Worker) || ((Worker) Thread.currentThread()).pool != this) {
            return;
        }
        synchronized (this) {
            blocked++;
            // Start spares for the waiting tasks, at most as many as are blocked now: when every
            // task blocks (2,000 sleeping goals) the pool doubles quickly; short tasks start none.
            int waiting = queue.size() - idle - starting;
            int start = Math.min(waiting, Math.min(blocked, maxWorkers - workers));
            for (int i = 0; i < start && !closed; i++) {
                startWorker();
            }
        }
    }

    public void endBlocking() {
        if (!(Thread.currentThread() instanceof Worker) || ((Worker) Thread.currentThread()).pool != this) {
            return;
        }
        synchronized (this) {
            blocked--;
        }
    }

    private void startWorker() {
        Worker w = new Worker(this, name + "-" + (++serial));
        workers++;
        starting++;
        threads.add(w);
        w.start();
    }

    private Runnable take(Worker w) throws InterruptedException {
        synchronized (this) {
            if (w.fresh) {
                w.fresh = false;
                starting--;
            }
            long deadline = 0;
            while (queue.isEmpty()) {
                if (closed) {
                    return null;
                }
                boolean spare = workers > coreWorkers;
                if (spare) {
                    long now = System.currentTimeMillis();
                    if (deadline == 0) {
                        deadline = now + SPARE_IDLE_MILLIS;
                    } else if (now >= deadline) {
                        return null;
                    }
                }
                idle++;
                try {
                    if (spare) {
                        wait(Math.max(1, deadline - System.currentTimeMillis()));
                    } else {
                        wait();
                    }
                } finally {
                    idle--;
                }
            }
            return queue.pollFirst();
        }
    }

    private void exit(Worker w) {
        synchronized (this) {
            workers--;
            threads.remove(w);
            notifyAll();
        }
    }

    /** Number of live worker threads. */
    public synchronized int getWorkerCount() {
        return workers;
    }

    /** Stops taking tasks, interrupts the workers and waits (bounded) for them to end. */
    @Override
    public void close() {
        List<Thread> copy;
        synchronized (this) {
            closed = true;
            queue.clear();
            notifyAll();
            copy = new ArrayList<>(threads);
        }
        for (Thread t : copy) {
            t.interrupt();
        }
        long deadline = System.currentTimeMillis() + 5_000;
        for (Thread t : copy) {
            try {
                long left = deadline - System.currentTimeMillis();
                if (left > 0) {
                    t.join(left);
                }
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                return;
            }
        }
    }

    /** Waits until every worker has ended (after close), up to {@code timeout}. */
    public boolean awaitTermination(long timeout, TimeUnit unit) throws InterruptedException {
        long deadline = System.nanoTime() + unit.toNanos(timeout);
        synchronized (this) {
            while (workers > 0) {
                long left = TimeUnit.NANOSECONDS.toMillis(deadline - System.nanoTime());
                if (left <= 0) {
                    return false;
                }
                wait(left);
            }
            return true;
        }
    }

    private static final class Worker extends Thread {
        final GoalExecutor pool;
        boolean fresh = true;

        Worker(GoalExecutor pool, String name) {
            super(null, null, name, pool.stackSize);
            this.pool = pool;
            setDaemon(true);
        }

        @Override
        public void run() {
            try {
                while (true) {
                    Runnable task;
                    try {
                        task = pool.take(this);
                    } catch (InterruptedException e) {
                        if (pool.closed) {
                            return;
                        }
                        continue;
                    }
                    if (task == null) {
                        return;
                    }
                    try {
                        task.run();
                    } catch (Throwable t) {
                        // a task must never kill its worker: report and go on
                        org.apache.logging.log4j.LogManager.getLogger(GoalExecutor.class)
                                .error("task failed on " + getName(), t);
                    }
                    Thread.interrupted(); // clear a stray interrupt before the next task
                }
            } finally {
                pool.exit(this);
            }
        }
    }
}
