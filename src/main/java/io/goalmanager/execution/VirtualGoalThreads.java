package io.goalmanager.execution;

import org.apache.logging.log4j.LogManager;

import java.lang.invoke.MethodHandles;
import java.lang.invoke.VarHandle;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.ConcurrentLinkedDeque;
import java.util.concurrent.RejectedExecutionException;
import java.util.concurrent.ThreadFactory;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.locks.LockSupport;

/**
 * Goal threads on virtual threads (JDK 21 and newer), found at run time: the project is compiled
 * for Java 17, so {@code Thread.ofVirtual()} is reached by reflection, once, for a
 * {@link ThreadFactory}.
 *
 * <ul>
 * <li><b>Runners</b>: virtual threads ({@code NAME-N}) that take tasks from a queue back to back,
 * as many computing at once as there are carriers. A runner whose queue is empty spins a moment,
 * then parks (at most as many idle runners as carriers, for {@link #IDLE_NANOS} at most) before it
 * ends, so that a stream of short goals costs neither a thread start nor a carrier wake-up each
 * (a thread per task did: 12 µs of CPU per small goal on JDK 25, against 4 on the platform pool).</li>
 * <li><b>Blocking</b>: a task that blocks (sleep, join, lock, primitive) keeps its runner, which
 * unmounts from its carrier, and another runner starts for the waiting tasks; so 100,000
 * sleeping goals need 100,000 small heap objects, not 100,000 stacks.</li>
 * <li><b>Compute-bound tasks</b>: the JDK's scheduler does not preempt a virtual thread, so a
 * scheduler thread ({@code NAME-ticker}) marks a runner that has computed for a slice
 * ({@link GoalExecutor#SLICE_MILLIS} ms) while tasks wait as compute-bound (another runner then
 * starts for them), and, while more runners compute than there are carriers, asks a
 * {@link GoalThreads.Preemptible} task that has run for a slice to come to a safe point; there
 * {@link #awaitTurn()} yields its carrier to the others (round robin).</li>
 * <li><b>The bound</b>: at most {@code maxThreads} runners at once; beyond it tasks wait, in order.</li>
 * </ul>
 */
final class VirtualGoalThreads implements GoalThreads {
    private static final long SLICE_NANOS = TimeUnit.MILLISECONDS.toNanos(GoalExecutor.SLICE_MILLIS);
    private static final long TICK_NANOS = SLICE_NANOS / 2;
    /** How long a compute-bound task that is asked to take turns lets its carrier go: 1% of a slice. */
    private static final long TURN_PARK_NANOS = SLICE_NANOS / 100;
    /** How long an idle runner waits for a task before it ends. */
    static final long IDLE_NANOS = TimeUnit.SECONDS.toNanos(2);
    /** Polls of the queue by a runner that found it empty before it parks (a few microseconds). */
    private static final int SPINS = 200;
    private static final int IDLE = 0;
    private static final int RUNNING = 1;
    private static final int SLOW = 2;
    private static final VarHandle STATE;

    static {
        try {
            STATE = MethodHandles.lookup().findVarHandle(Runner.class, "state", int.class);
        } catch (ReflectiveOperationException e) {
            throw new ExceptionInInitializerError(e);
        }
    }

    private final String name;
    private final int maxThreads;
    private final int carriers;
    private final ThreadFactory factory;
    /** The waiting tasks (each end on a cache line of its own: see TaskQueue). */
    private final TaskQueue queue = new TaskQueue();
    /** Runners alive. */
    private final AtomicInteger live = new AtomicInteger();
    /** Runners in a blocking step. */
    private final AtomicInteger blocked = new AtomicInteger();
    /** Runners marked compute-bound by the ticker. */
    private final AtomicInteger slow = new AtomicInteger();
    /** Runners polling the empty queue for a moment (a line of its own: execute() reads it per task). */
    private final Spinners spinners = new Spinners(0);
    /** Runners parked for want of a task, and their count (the deque's size is a walk). */
    private final ConcurrentLinkedDeque<Runner> idle = new ConcurrentLinkedDeque<>();
    private final AtomicInteger idleCount = new AtomicInteger();
    /** Runners computing (not idle, not in a blocking step): the ones the ticker looks at. */
    private final Set<Runner> running = ConcurrentHashMap.newKeySet();
    /**
     * Every live runner by its thread: for close() to interrupt them and for the blocking calls to
     * find the caller's. Not a ThreadLocal: that would give each of 100,000 sleeping goals a map of
     * its own (about 150 bytes more per goal, kept while it sleeps).
     */
    private final ConcurrentHashMap<Thread, Runner> threads = new ConcurrentHashMap<>();
    private final Thread ticker;
    private volatile boolean tickerParked;
    private volatile boolean closed;

    /** Whether this JVM has virtual threads (JDK 21 and newer). */
    static boolean available() {
        return VirtualThreadApi.available();
    }

    /**
     * @param name       thread name prefix
     * @param maxThreads the most tasks running at once
     */
    VirtualGoalThreads(String name, int maxThreads) {
        if (!available()) {
            throw new UnsupportedOperationException("virtual threads need JDK 21 or newer (this is " + Runtime.version() + ")");
        }
        this.name = name;
        this.maxThreads = Math.max(1, maxThreads);
        this.carriers = Integer.getInteger("jdk.virtualThreadScheduler.parallelism",
                Runtime.getRuntime().availableProcessors());
        this.factory = VirtualThreadApi.factory(name + "-");
        this.ticker = new Thread(this::tickLoop, name + "-ticker");
        ticker.setDaemon(true);
        ticker.start();
    }

    @Override
    public Kind kind() {
        return Kind.VIRTUAL;
    }

    @Override
    public void execute(Runnable task) {
        if (closed) {
            throw new RejectedExecutionException(name + " is closed");
        }
        queue.offer(task);
        if (spinners.spinning > 0) {
            return; // a spinning runner takes it (or, having taken another, starts one: see spin())
        }
        if (!wakeIdle() && !(runnable() < carriers && startRunner()) && tickerParked) {
            wakeTicker(); // it starts a runner when the computing ones hold on for a slice
        }
    }

    /** Runners that compute or are about to: not blocked, not idle, not marked compute-bound. */
    private int runnable() {
        return live.get() - blocked.get() - idleCount.get() - slow.get();
    }

    /** Unparks an idle runner for a queued task; false when none is idle. */
    private boolean wakeIdle() {
        Runner w = idle.pollFirst();
        if (w == null) {
            return false;
        }
        LockSupport.unpark(w.thread);
        return true;
    }

    /** Tasks wait: wakes or starts runners for them while fewer than the carriers compute. */
    private void ensureRunners() {
        while (!queue.isEmpty() && !closed && spinners.spinning == 0) {
            if (wakeIdle()) {
                return;
            }
            if (runnable() >= carriers || !startRunner()) {
                return;
            }
        }
    }

    /** Starts a runner, which takes the queue's first task; false at the bound or without memory. */
    private boolean startRunner() {
        int n;
        do {
            n = live.get();
            if (n >= maxThreads) {
                return false;
            }
        } while (!live.compareAndSet(n, n + 1));
        Thread t = null;
        try {
            Runner r = new Runner();
            t = factory.newThread(r);
            r.thread = t;
            threads.put(t, r);
            t.start();
            return true;
        } catch (OutOfMemoryError | InternalError | IllegalStateException e) {
            // no memory for one more thread: the tasks wait (the ticker tries again)
            if (t != null) {
                threads.remove(t);
            }
            exited();
            wakeTicker();
            return false;
        }
    }

    private final class Runner implements Runnable {
        Thread thread;
        /** The task running, for the ticker; null between tasks. */
        volatile Runnable task;
        /** When the current run (a task's start, or the end of a blocking step) began. */
        volatile long started;
        volatile boolean turnRequested;
        /** IDLE, RUNNING or SLOW (marked compute-bound), set by compare-and-set (see endRun). */
        volatile int state;
        /** Nesting of blocking steps (a suspension inside a sleep's checkpoint): the owner's only. */
        int depth;
        /**
         * Whether the last task blocked, or none ran yet (a runner started for a task that another
         * took): then it does not spin. The owner's only.
         */
        boolean taskBlocked = true;

        @Override
        public void run() {
            try {
                Runnable t = queue.poll();
                while (!closed) {
                    if (t == null && !taskBlocked) {
                        // not after a task that blocked: other threads waking from their sleeps may
                        // wait for a carrier (the scheduler's queue is not ours to see)
                        t = spin();
                    }
                    if (t == null) {
                        if (idleCount.get() >= carriers) {
                            break; // enough runners wait already
                        }
                        t = idleWait();
                        if (t == null) {
                            break;
                        }
                    }
                    runTask(t);
                    t = closed ? null : queue.poll();
                }
            } finally {
                threads.remove(thread);
                exited();
                if (!closed && !queue.isEmpty()) {
                    ensureRunners(); // a task queued while this runner still counted as one
                }
            }
        }

        private void runTask(Runnable t) {
            task = t;
            taskBlocked = false;
            beginRun();
            try {
                t.run();
            } catch (Throwable e) {
                report(e);
            } finally {
                endRun(this);
                task = null;
                if (depth > 0) { // a blocking step the task left without endBlocking
                    depth = 0;
                    blocked.decrementAndGet();
                }
            }
            Thread.interrupted(); // a stray interrupt must not reach the next task
        }

        /** A run starts: computing from now, a fresh slice. */
        void beginRun() {
            started = System.nanoTime();
            state = RUNNING;
            running.add(this);
            if (tickerParked) {
                wakeTicker();
            }
        }

        /**
         * Polls the empty queue a moment, while no other runner waits for a carrier (then the
         * spinning costs nobody); null when nothing came.
         */
        private Runnable spin() {
            if (spinners.spinning > 0 || live.get() - blocked.get() - idleCount.get() > carriers) {
                // one spinner at most: two would take both cores from the thread that submits
                // (measured: half the JVMs then spun in the queue's poll at 13-15 µs per goal)
                return null;
            }
            Runnable t = null;
            spinners.add(1);
            try {
                for (int i = 0; i < SPINS && t == null && !closed; i++) {
                    Thread.onSpinWait();
                    t = queue.poll();
                }
            } finally {
                spinners.add(-1);
            }
            if (t == null) {
                t = queue.poll(); // offered after the last poll, while this runner still counted as spinning
            }
            if (t != null && !queue.isEmpty()) {
                ensureRunners(); // more tasks came, counting on a spinner that took only one
            }
            return t;
        }

        /** Parks until a task comes (up to IDLE_NANOS); null on time-out or close. */
        private Runnable idleWait() {
            idleCount.incrementAndGet();
            idle.addFirst(this);
            try {
                long deadline = System.nanoTime() + IDLE_NANOS;
                while (!closed) {
                    Runnable t = queue.poll(); // after announcing itself: a task offered just before is not lost
                    if (t != null) {
                        return t;
                    }
                    long left = deadline - System.nanoTime();
                    if (left <= 0) {
                        return null;
                    }
                    if (!idle.contains(this)) {
                        idle.addFirst(this); // woken for a task another runner took: idle again
                    }
                    LockSupport.parkNanos(VirtualGoalThreads.this, left);
                }
                return null;
            } finally {
                idle.remove(this);
                idleCount.decrementAndGet();
                Thread.interrupted(); // close() interrupts idle runners; a task must not see it
            }
        }
    }

    /** A run ends (the task's end, or a blocking step): no longer computing; a compute-bound mark ends with it. */
    private void endRun(Runner r) {
        running.remove(r);
        r.turnRequested = false;
        if ((int) STATE.getAndSet(r, IDLE) == SLOW) {
            slow.decrementAndGet();
        }
    }

    private void exited() {
        if (live.decrementAndGet() == 0) {
            synchronized (this) {
                notifyAll();
            }
        }
    }

    private static void report(Throwable t) {
        try {
            LogManager.getLogger(GoalExecutor.class).error("task failed on " + Thread.currentThread().getName(), t);
        } catch (Throwable ignored) {
            // nothing left to report with
        }
    }

    @Override
    public void beginBlocking() {
        Runner r = threads.get(Thread.currentThread());
        if (r == null || r.depth++ > 0) {
            return;
        }
        r.taskBlocked = true;
        endRun(r); // a blocked virtual thread holds no carrier
        blocked.incrementAndGet();
        if (!queue.isEmpty() && spinners.spinning == 0 && !wakeIdle()) {
            // a runner in its place for the waiting tasks, however many others compute (woken
            // sleepers, say): the blocked ones would otherwise keep the queue waiting behind them
            startRunner();
        }
    }

    @Override
    public void endBlocking() {
        Runner r = threads.get(Thread.currentThread());
        if (r == null || r.depth == 0 || --r.depth > 0) {
            return;
        }
        blocked.decrementAndGet();
        r.beginRun();
    }

    @Override
    public boolean turnRequested() {
        Runner r = threads.get(Thread.currentThread());
        return r != null && r.turnRequested;
    }

    @Override
    public void awaitTurn() throws InterruptedException {
        Runner r = threads.get(Thread.currentThread());
        if (r == null || !r.turnRequested) {
            return;
        }
        r.turnRequested = false;
        // Not Thread.yield(): the JDK's scheduler puts a yielding virtual thread on its carrier's own
        // queue, which that carrier takes from first, so busy threads would keep new ones from ever
        // starting (measured: ProgressTest's quick goal stayed PENDING). A short timed park is
        // resumed through the scheduler's shared queue, behind the threads already waiting there.
        LockSupport.parkNanos(this, TURN_PARK_NANOS);
        r.started = System.nanoTime();
        if (closed || Thread.interrupted()) {
            throw new InterruptedException();
        }
    }

    // ------------------------------------------------------------------ the scheduler

    private void wakeTicker() {
        tickerParked = false;
        LockSupport.unpark(ticker);
    }

    private void tickLoop() {
        while (!closed) {
            try {
                if (running.isEmpty() && queue.isEmpty()) {
                    tickerParked = true;
                    if (running.isEmpty() && queue.isEmpty() && !closed) { // re-check after announcing
                        LockSupport.park(this);
                    }
                    tickerParked = false;
                    continue;
                }
                tick(System.nanoTime());
                LockSupport.parkNanos(this, TICK_NANOS);
            } catch (Throwable e) {
                // an OutOfMemoryError here must not end the turns for good
                LockSupport.parkNanos(this, TICK_NANOS);
            }
        }
    }

    /**
     * While tasks wait, marks the runners that have computed for a slice as compute-bound and starts
     * runners for the waiting tasks; while more runners compute than there are carriers, asks the
     * tasks that have computed for a slice to yield.
     */
    private void tick(long now) {
        if (!queue.isEmpty()) {
            for (Runner r : running) {
                if (now - r.started >= SLICE_NANOS && STATE.compareAndSet(r, RUNNING, SLOW)) {
                    slow.incrementAndGet();
                }
            }
            ensureRunners(); // also the tasks a failed thread start left waiting
        }
        if (live.get() - blocked.get() - idleCount.get() <= carriers) {
            return; // each computing runner has a carrier: nobody waits for one
        }
        for (Runner r : running) {
            Runnable t = r.task;
            if (!r.turnRequested && now - r.started >= SLICE_NANOS && t instanceof Preemptible) {
                r.turnRequested = true;
                try {
                    ((Preemptible) t).requestSafePoint();
                } catch (RuntimeException e) {
                    r.turnRequested = false;
                }
            }
        }
    }

    @Override
    public int getWorkerCount() {
        return live.get() - idleCount.get(); // the runners with a task, not the idle ones
    }

    @Override
    public void close() {
        closed = true;
        queue.clear();
        wakeTicker();
        ticker.interrupt();
        Thread[] copy = threads.keySet().toArray(new Thread[0]);
        for (Thread t : copy) {
            t.interrupt();
        }
        long deadline = System.currentTimeMillis() + 5_000;
        try {
            ticker.join(Math.max(1, deadline - System.currentTimeMillis()));
            for (Thread t : copy) {
                long left = deadline - System.currentTimeMillis();
                if (left <= 0) {
                    return;
                }
                t.join(left);
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    @Override
    public boolean awaitTermination(long timeout, TimeUnit unit) throws InterruptedException {
        long deadline = System.nanoTime() + unit.toNanos(timeout);
        synchronized (this) {
            while (live.get() > 0) {
                long left = TimeUnit.NANOSECONDS.toMillis(deadline - System.nanoTime());
                if (left <= 0) {
                    return false;
                }
                wait(left);
            }
            return true;
        }
    }
}
