package io.goalmanager.service;

import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.Executor;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.RejectedExecutionException;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.ScheduledFuture;
import java.util.concurrent.ThreadPoolExecutor;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;

/**
 * The bounded, named threads that serve HTTP requests, with a watchdog on blocking I/O.
 *
 * <p>The JDK server reads a request's line and headers on the thread it hands the exchange to, so a
 * client that sends half a request and stalls would hold that thread for ever. Each task therefore
 * runs under a deadline: exchanges the server hands over start with the request timeout (headers and
 * body must arrive within it), writes of responses get the write timeout. When a deadline passes the
 * watchdog interrupts the thread; the blocked socket channel is interruptible, so it closes and the
 * thread is free again. The deadlines belong to this pool, so two servers in one JVM never share them
 * (the JDK's own {@code sun.net.httpserver.maxReqTime} is process-wide and would also cut long polls).
 */
final class WorkerPool implements Executor, AutoCloseable {
    private static final long CHECK_MILLIS = 100;

    private final ThreadPoolExecutor pool;
    private final Set<Task> running = ConcurrentHashMap.newKeySet();
    private final ThreadLocal<Task> current = new ThreadLocal<>();
    private final long requestTimeoutNanos;
    private final ScheduledFuture<?> check;

    WorkerPool(String name, int threads, long requestTimeoutMillis, ScheduledExecutorService timer) {
        AtomicInteger n = new AtomicInteger();
        this.pool = new ThreadPoolExecutor(threads, threads, 30, TimeUnit.SECONDS, new LinkedBlockingQueue<>(), r -> {
            // a larger stack than the default: context trees of deep recursion are written recursively
            Thread t = new Thread(null, r, name + "-" + n.incrementAndGet(), 4L << 20);
            t.setDaemon(true);
            return t;
        });
        this.requestTimeoutNanos = TimeUnit.MILLISECONDS.toNanos(requestTimeoutMillis);
        this.check = timer.scheduleWithFixedDelay(this::expire, CHECK_MILLIS, CHECK_MILLIS, TimeUnit.MILLISECONDS);
    }

    /**
     * Runs an exchange the JDK server hands over: it starts reading the request, so it gets the request
     * deadline. Never throws: the JDK server would leak the connection on a rejected task, so once
     * closed the task runs anyway and finds its connection closed.
     */
    @Override
    public void execute(Runnable exchange) {
        Task t = new Task(exchange, System.nanoTime() + requestTimeoutNanos);
        try {
            pool.execute(t);
        } catch (RejectedExecutionException e) {
            t.run();
        }
    }

    /**
     * Runs one of the service's own tasks (a delayed response, an event stream write) without a
     * deadline. Returns false once the pool is shut down: the task is not run, because the caller may
     * be a goal thread that must never block on a client.
     */
    boolean dispatch(Runnable task) {
        try {
            pool.execute(new Task(task, 0));
            return true;
        } catch (RejectedExecutionException e) {
            return false;
        }
    }

    /** Sets the deadline of the calling thread's current blocking I/O ({@code millis} from now). */
    void deadline(long millis) {
        Task t = current.get();
        if (t != null) {
            t.setDeadline(System.nanoTime() + TimeUnit.MILLISECONDS.toNanos(millis));
        }
    }

    /** The calling thread's blocking I/O is done: no deadline until the next {@link #deadline}. */
    void clearDeadline() {
        Task t = current.get();
        if (t != null) {
            t.setDeadline(0);
        }
    }

    /** A handle on the calling thread's task, to cut its blocking I/O short from another thread; null off the pool. */
    IoHandle currentIo() {
        return current.get();
    }

    /** Lets another thread end a task's blocking I/O at once (a subscriber that fell too far behind). */
    interface IoHandle {
        /** Interrupts the task's thread if it is still in blocking I/O (under a deadline). */
        void interruptIo();
    }

    private void expire() {
        long now = System.nanoTime();
        for (Task t : running) {
            t.expireIfDue(now);
        }
    }

    /** Stops the threads: waits {@code millis} for tasks to end, then interrupts them. */
    void shutdown(long millis) {
        check.cancel(false);
        pool.shutdown();
        try {
            if (!pool.awaitTermination(millis, TimeUnit.MILLISECONDS)) {
                pool.shutdownNow();
                pool.awaitTermination(millis, TimeUnit.MILLISECONDS);
            }
        } catch (InterruptedException e) {
            pool.shutdownNow();
            Thread.currentThread().interrupt();
        }
    }

    @Override
    public void close() {
        shutdown(1_000);
    }

    /** A task and its I/O deadline; interrupts happen under its lock so they never reach the next task. */
    private final class Task implements Runnable, IoHandle {
        private final Runnable body;
        private long deadline; // System.nanoTime(); 0 = none
        private Thread thread;
        private boolean done;

        Task(Runnable body, long deadline) {
            this.body = body;
            this.deadline = deadline;
        }

        synchronized void setDeadline(long d) {
            deadline = d;
        }

        synchronized void expireIfDue(long now) {
            if (!done && thread != null && deadline != 0 && now - deadline >= 0) {
                deadline = 0;
                thread.interrupt(); // closes the interruptible socket channel the thread is blocked on
            }
        }

        @Override
        public synchronized void interruptIo() {
            if (!done && thread != null && deadline != 0) {
                deadline = 0;
                thread.interrupt();
            }
        }

        @Override
        public void run() {
            synchronized (this) {
                thread = Thread.currentThread();
            }
            current.set(this);
            running.add(this);
            try {
                body.run();
            } finally {
                running.remove(this);
                current.remove();
                synchronized (this) {
                    done = true;
                }
                Thread.interrupted(); // a late watchdog interrupt must not reach the next task
            }
        }
    }
}
