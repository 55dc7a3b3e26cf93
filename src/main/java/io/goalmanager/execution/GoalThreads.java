package io.goalmanager.execution;

import java.util.concurrent.Executor;
import java.util.concurrent.TimeUnit;

/**
 * Where goals and async blocks run, as the interpreter sees it: tasks to run, blocking steps
 * announced around their wait, and turns that a compute-bound task takes at its safe points (a
 * script's checkpoint). {@link GoalExecutor} implements it on platform threads (any JDK); on JDK 21
 * and newer a pool of virtual threads implements it with a thread per task, which gives up its
 * carrier in {@link #awaitTurn()}. Which one a Goal Manager uses is its {@link Kind}.
 */
public interface GoalThreads extends Executor, AutoCloseable {
    /**
     * System property that chooses the kind when the builder does not: {@code auto} (the default:
     * virtual threads when the JDK has them), {@code platform}, {@code virtual}.
     */
    String KIND_PROPERTY = "goalmanager.goalThreads";

    /** Which threads goals, async blocks and primitives run on. */
    enum Kind {
        /** Virtual threads when the JDK has them (21 and newer), else platform threads. */
        AUTO,
        /** A pool of platform threads ({@link GoalExecutor}), on any JDK. */
        PLATFORM,
        /** A virtual thread per task; fails to start on a JDK without them. */
        VIRTUAL;

        /** The kind when neither the builder nor the system property names one. */
        public static final Kind DEFAULT = AUTO;

        /**
         * {@code requested}, or the system property {@link #KIND_PROPERTY} when null (default
         * {@link #DEFAULT}), resolved to PLATFORM or VIRTUAL: on JDK 21 and newer the default is
         * VIRTUAL, on JDK 17 PLATFORM.
         */
        public static Kind resolve(Kind requested) {
            Kind k = requested;
            if (k == null) {
                String p = System.getProperty(KIND_PROPERTY, DEFAULT.name()).trim();
                try {
                    k = Kind.valueOf(p.toUpperCase(java.util.Locale.ROOT));
                } catch (IllegalArgumentException e) {
                    throw new IllegalArgumentException(KIND_PROPERTY + " must be auto, platform or virtual: '" + p + "'");
                }
            }
            if (k == AUTO) {
                return virtualAvailable() ? VIRTUAL : PLATFORM;
            }
            if (k == VIRTUAL && !virtualAvailable()) {
                throw new IllegalStateException("virtual goal threads need JDK 21 or newer; this is " + Runtime.version());
            }
            return k;
        }

        /** Whether this JVM has virtual threads. */
        public static boolean virtualAvailable() {
            return VirtualGoalThreads.available();
        }
    }

    /** The kind of these threads: {@link Kind#PLATFORM} or {@link Kind#VIRTUAL}. */
    Kind kind();

    /**
     * A task that can be asked to reach a safe point soon, where it calls {@link #turnRequested()}
     * (a goal: its next checkpoint).
     */
    interface Preemptible extends Runnable {
        /** Called from the pool's scheduler: must be quick, must not block, any thread. */
        void requestSafePoint();
    }

    /** Runs {@code task} on a goal thread, as soon as one is free. */
    @Override
    void execute(Runnable task);

    /**
     * Runs {@code task} as {@link #execute} does, except that the wake-up of a goal thread for it
     * may be left to {@code wakeUp}: the pool hands {@code wakeUp} one wake-up to run, at most one
     * at a time whatever the number of tasks given meanwhile, and the tasks given before it runs
     * start when it runs (or sooner, when a goal thread is awake anyway). For a caller that submits
     * tasks in bursts from a loop of its own, with {@code wakeUp} queuing the wake-up at the end of
     * the loop's pass (the HTTP service's selector): one goal thread woken per burst instead of one
     * per task. {@code wakeUp} must run what it is given soon; if it refuses, the wake-up is done
     * at once. The default runs the task as {@link #execute} does.
     */
    default void execute(Runnable task, Executor wakeUp) {
        execute(task);
    }

    /** The calling task is about to block (sleep, join, lock, primitive, suspension); pair with {@link #endBlocking()}. */
    void beginBlocking();

    void endBlocking();

    /** True when the calling thread is asked to let other compute-bound tasks run: cheap, called at safe points. */
    boolean turnRequested();

    /**
     * Waits for the calling thread's next turn when {@link #turnRequested()}; returns at once otherwise.
     *
     * @throws InterruptedException when the thread is interrupted meanwhile (a cancel, a timeout, close)
     */
    void awaitTurn() throws InterruptedException;

    /** Number of live threads. */
    int getWorkerCount();

    /** Stops taking tasks, interrupts the threads and waits (bounded) for them to end. */
    @Override
    void close();

    /** Waits until every thread has ended (after close), up to {@code timeout}. */
    boolean awaitTermination(long timeout, TimeUnit unit) throws InterruptedException;
}
