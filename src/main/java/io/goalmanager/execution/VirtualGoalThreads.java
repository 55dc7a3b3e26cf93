package io.goalmanager.execution;

import org.apache.logging.log4j.LogManager;

import java.lang.reflect.Method;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.ConcurrentLinkedDeque;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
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
 * <li>Every task gets a virtual thread of its own ({@code NAME-N}); a blocking step (sleep, join,
 * lock, primitive) unmounts it from its carrier, so 100,000 sleeping goals need 100,000 small
 * heap objects, not 100,000 stacks.</li>
 * <li><b>Compute-bound tasks</b>: the JDK's scheduler does not preempt a virtual thread, so a
 * scheduler thread ({@code NAME-ticker}) asks a {@link GoalThreads.Preemptible} task that has run
 * for a slice ({@link GoalExecutor#SLICE_MILLIS} ms) without blocking, while more tasks run than
 * there are carriers, to come to a safe point; there {@link #awaitTurn()} yields its carrier to
 * the others (round robin).</li>
 * <li><b>The bound</b>: at most {@code maxThreads} tasks at once; beyond it tasks wait, in order.</li>
 * </ul>
 */
final class VirtualGoalThreads implements GoalThreads {
    private static final long SLICE_NANOS = TimeUnit.MILLISECONDS.toNanos(GoalExecutor.SLICE_MILLIS);
    private static final long TICK_NANOS = SLICE_NANOS / 2;
    /** How long a compute-bound task that is asked to take turns lets its carrier go: 1% of a slice. */
    private static final long TURN_PARK_NANOS = SLICE_NANOS / 100;
    private static final Method OF_VIRTUAL = find(Thread.class, "ofVirtual");

    private final String name;
    private final int maxThreads;
    private final int carriers;
    private final ThreadFactory factory;
    private final ConcurrentLinkedDeque<Runnable> queue = new ConcurrentLinkedDeque<>();
    private final AtomicInteger live = new AtomicInteger();
    /** Runners computing (not between tasks, not in a blocking step): the ones the ticker looks at. */
    private final Set<Runner> running = ConcurrentHashMap.newKeySet();
    /**
     * Every live thread's runner: for close() to interrupt them and for the blocking calls to find
     * the caller's. Not a ThreadLocal: that would give each of 100,000 sleeping goals a map of
     * its own (about 150 bytes more per goal, kept while it sleeps).
     */
    private final ConcurrentHashMap<Thread, Runner> threads = new ConcurrentHashMap<>();
    private final Thread ticker;
    private volatile boolean tickerParked;
    private volatile boolean closed;

    /** Whether this JVM has virtual threads (JDK 21 and newer). */
    static boolean available() {
        return OF_VIRTUAL != null;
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
        this.factory = virtualFactory(name + "-");
        this.ticker = new Thread(this::tickLoop, name + "-ticker");
        ticker.setDaemon(true);
        ticker.start();
    }

    /** A factory of virtual threads named {@code prefixN}, N from 1. */
    static ThreadFactory virtualFactory(String prefix) {
        try {
            Object builder = OF_VIRTUAL.invoke(null);
            Class<?> builderType = Class.forName("java.lang.Thread$Builder");
            builder = builderType.getMethod("name", String.class, long.class).invoke(builder, prefix, 1L);
            return (ThreadFactory) builderType.getMethod("factory").invoke(builder);
        } catch (ReflectiveOperationException e) {
            throw new IllegalStateException("cannot make virtual threads", e);
        }
    }

    /** An executor that starts a virtual thread per task, named {@code prefixN}. */
    static ExecutorService perTaskExecutor(String prefix) {
        try {
            Method m = Executors.class.getMethod("newThreadPerTaskExecutor", ThreadFactory.class);
            return (ExecutorService) m.invoke(null, virtualFactory(prefix));
        } catch (ReflectiveOperationException e) {
            throw new IllegalStateException("cannot make virtual threads", e);
        }
    }

    private static Method find(Class<?> c, String method) {
        try {
            return c.getMethod(method);
        } catch (NoSuchMethodException e) {
            return null;
        }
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
        if (queue.isEmpty()) {
            int n = live.get();
            if (n < maxThreads && live.compareAndSet(n, n + 1)) {
                start(task);
                return;
            }
        }
        queue.offer(task);
        drain();
    }

    /** Starts threads for queued tasks while there is room. */
    private void drain() {
        while (!queue.isEmpty() && !closed) {
            int n = live.get();
            if (n >= maxThreads) {
                return;
            }
            if (live.compareAndSet(n, n + 1)) {
                Runnable t = queue.poll();
                if (t == null) {
                    exited();
                    continue;
                }
                start(t);
            }
        }
    }

    /** Starts a thread for {@code task}, counted in {@link #live} already. */
    private void start(Runnable task) {
        Thread t = null;
        try {
            Runner r = new Runner(task, System.nanoTime());
            t = factory.newThread(r);
            threads.put(t, r);
            t.start();
        } catch (OutOfMemoryError | InternalError | IllegalStateException e) {
            // no memory for one more thread: the task waits (the ticker tries again)
            if (t != null) {
                threads.remove(t);
            }
            queue.offerFirst(task);
            live.decrementAndGet();
            wakeTicker();
        }
    }

    private final class Runner implements Runnable {
        Runnable task;
        Thread thread;
        volatile long started;
        volatile boolean turnRequested;

        Runner(Runnable task, long started) {
            this.task = task;
            this.started = started;
        }

        @Override
        public void run() {
            thread = Thread.currentThread();
            try {
                while (task != null) {
                    // a slice counts from when the thread runs, not from when it was started: a task that
                    // waited for a carrier must not be asked to take turns before its first step
                    started = System.nanoTime();
                    running.add(this);
                    if (tickerParked) {
                        wakeTicker();
                    }
                    try {
                        task.run();
                    } catch (Throwable e) {
                        report(e);
                    } finally {
                        running.remove(this);
                        turnRequested = false;
                    }
                    Thread.interrupted(); // a stray interrupt must not reach the next task
                    task = closed ? null : queue.poll();
                }
            } finally {
                threads.remove(thread);
                exited();
                drain(); // a task queued just before this thread counted itself out
            }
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
        if (r != null) {
            running.remove(r); // a blocked virtual thread holds no carrier
            r.turnRequested = false;
        }
    }

    @Override
    public void endBlocking() {
        Runner r = threads.get(Thread.currentThread());
        if (r != null) {
            r.started = System.nanoTime();
            running.add(r);
            if (tickerParked) {
                wakeTicker();
            }
        }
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
                drain(); // tasks a failed thread start left waiting
                LockSupport.parkNanos(this, TICK_NANOS);
            } catch (Throwable e) {
                // an OutOfMemoryError here must not end the turns for good
                LockSupport.parkNanos(this, TICK_NANOS);
            }
        }
    }

    /** Asks the tasks that have computed for a slice to yield, when more compute than carriers. */
    private void tick(long now) {
        if (live.get() <= carriers) {
            return; // each thread has a carrier: nobody waits for one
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
        return live.get();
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
