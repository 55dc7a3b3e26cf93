package io.goalmanager.service;

import org.eclipse.jetty.io.Connection;
import org.eclipse.jetty.io.ManagedSelector;
import org.eclipse.jetty.util.thread.QueuedThreadPool;

import java.util.concurrent.Executor;
import java.util.concurrent.atomic.LongAdder;

/**
 * The service's thread pool: Jetty's {@link QueuedThreadPool}, except where a connection is resumed
 * by a thread that is not one of its own.
 *
 * <p>A long poll (and {@code POST /goals?wait=}) is answered on the goal thread that ended its goal.
 * Once that answer is out, Jetty resumes reading the connection by handing the connection to the
 * pool, which wakes an idle worker only to find (nearly always) nothing to read yet and ask the
 * selector to watch the connection again; on two cores that wake-up and the worker's switches in and
 * out cost about as much as the answer. This pool hands such a resumption to the selector thread
 * instead, as an update of its loop: no thread is woken while the selector is busy, only the selector
 * while it waits. The selector reads the connection as it reads every connection (the service's
 * handler never blocks). The goal thread only queues the update: it never reads a request, so no
 * client can keep a goal thread busy.
 *
 * <p>The other way round, a goal submitted on the selector leaves the wake-up of the goal thread
 * that runs it to the end of the selector's pass over its ready connections ({@link #atPassEnd}):
 * with many clients the selector submits several goals per pass, and one goal thread woken for all
 * of them takes them back to back, instead of one woken (and parked again) per goal.
 */
final class ServerThreads extends QueuedThreadPool {
    // set on each of this pool's threads as it starts: a resumption from one of them goes Jetty's way
    private final ThreadLocal<Boolean> own = new ThreadLocal<>();
    private final LongAdder onSelector = new LongAdder();
    private final LongAdder passEnds = new LongAdder();
    private volatile ManagedSelector selector;

    ServerThreads(int maxThreads, int minThreads) {
        super(maxThreads, minThreads);
    }

    /** From now on, connections resumed by other threads are resumed on {@code s} (the connector's only selector). */
    void resumeOn(ManagedSelector s) {
        this.selector = s;
    }

    /**
     * Runs a task at the end of the selector's pass over its ready connections, as an update of its
     * loop (at once before the selector is known): where the handler leaves the wake-up of the goal
     * thread for the goals it submitted in that pass.
     */
    final Executor atPassEnd = task -> {
        ManagedSelector s = selector;
        if (s == null) {
            task.run();
        } else {
            passEnds.increment();
            s.submit(sel -> task.run());
        }
    };

    /** Tasks given to {@link #atPassEnd} so far (for tests). */
    long wakeUpsAtPassEnd() {
        return passEnds.sum();
    }

    /** Connections resumed on the selector so far (for tests). */
    long resumedOnSelector() {
        return onSelector.sum();
    }

    @Override
    public Thread newThread(Runnable runnable) {
        return super.newThread(() -> {
            own.set(Boolean.TRUE);
            runnable.run();
        });
    }

    @Override
    public void execute(Runnable job) {
        // a connection resumed after an answer that another thread wrote: by the time it runs, its
        // client may have sent the next request, so its next read goes to the socket
        if (job instanceof Connection c && c.getEndPoint() instanceof ServiceConnector.ReadWhenReady r) {
            r.readAtOnce();
        }
        ManagedSelector s = selector;
        if (s != null && job instanceof Connection && own.get() == null) {
            onSelector.increment();
            s.submit(sel -> job.run());
            return;
        }
        super.execute(job);
    }
}
