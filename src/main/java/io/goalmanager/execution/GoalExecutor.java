package io.goalmanager.execution;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ConcurrentLinkedDeque;
import java.util.concurrent.ConcurrentLinkedQueue;
import java.util.concurrent.Executor;
import java.util.concurrent.RejectedExecutionException;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.locks.LockSupport;

/**
 * The threads goals and async blocks run on: a few core workers that take tasks back to back
 * (cheap for many short goals: an idle worker spins a moment before it parks, so a stream of
 * goals does not pay a thread wake-up each), plus spare workers started while tasks wait and
 * workers are blocked (sleeping, joining, waiting for a lock or a primitive), so that 2,000
 * sleeping goals do not queue behind each other. Spare workers end after a short idle time.
 * Threads are named {@code NAME-N}, have a large stack (deep recursion in scripts), and all end
 * on {@link #close()}.
 */
public final class GoalExecutor implements Executor, AutoCloseable {
    private static final long SPARE_IDLE_NANOS = TimeUnit.SECONDS.toNanos(2);
    private static final int SPINS = 200;

    private final String name;
    private final int coreWorkers;
    private final int maxWorkers;
    private final long stackSize;
    private final ConcurrentLinkedQueue<Runnable> queue = new ConcurrentLinkedQueue<>();
    private final AtomicInteger queued = new AtomicInteger();
    private final AtomicInteger spinning = new AtomicInteger();
    private final ConcurrentLinkedDeque<Worker> parked = new ConcurrentLinkedDeque<>();
    private final List<Thread> threads = new ArrayList<>();
    // guarded by this
    private int workers;
    private int blocked;
    private int starting;
    private int serial;
    private volatile boolean closed;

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
        if (closed) {
            throw new RejectedExecutionException(name + " is closed");
        }
        queue.offer(task);
        queued.incrementAndGet();
        if (spinning.get() > 0) {
            return; // a spinning worker takes it
        }
        Worker w = parked.pollFirst();
        if (w != null) {
            LockSupport.unpark(w);
            return;
        }
        synchronized (this) {
            if (workers - blocked < coreWorkers && workers < maxWorkers && !closed) {
                startWorker(); // too few runnable workers: the others are blocked (or none yet)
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
            int waiting = queued.get() - starting - parked.size() - spinning.get();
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

    private Runnable poll() {
        Runnable t = queue.poll();
        if (t != null) {
            queued.decrementAndGet();
        }
        return t;
    }

    /** The next task, or null when the worker should end (closed, or an idle spare). */
    private Runnable take(Worker w) {
        if (w.fresh) {
            w.fresh = false;
            synchronized (this) {
                starting--;
            }
        }
        while (!closed) {
            Runnable t = poll();
            if (t != null) {
                return t;
            }
            spinning.incrementAndGet();
            try {
                for (int i = 0; i < SPINS && t == null; i++) {
                    Thread.onSpinWait();
                    t = poll();
                }
            } finally {
                spinning.decrementAndGet();
            }
            if (t != null) {
                return t;
            }
            boolean spare;
            synchronized (this) {
                spare = workers > coreWorkers;
            }
            parked.addFirst(w);
            // re-check after announcing ourselves: a task offered just before is not lost
            t = poll();
            if (t != null) {
                parked.remove(w);
                return t;
            }
            if (closed) {
                parked.remove(w);
                return null;
            }
            long start = System.nanoTime();
            if (spare) {
                LockSupport.parkNanos(this, SPARE_IDLE_NANOS);
            } else {
                LockSupport.park(this);
            }
            boolean stillParked = parked.remove(w);
            if (spare && stillParked && System.nanoTime() - start >= SPARE_IDLE_NANOS && queued.get() == 0) {
                synchronized (this) {
                    if (workers > coreWorkers) {
                        return null; // an idle spare ends
                    }
                }
            }
        }
        return null;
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
            copy = new ArrayList<>(threads);
        }
        queue.clear();
        for (Thread t : copy) {
            LockSupport.unpark(t);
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
                    Runnable task = pool.take(this);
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
