package io.goalmanager.execution;

import java.util.concurrent.Executor;
import java.util.concurrent.TimeUnit;

/**
 * Where goals and async blocks run, as the interpreter sees it: tasks to run, blocking steps
 * announced around their wait, and turns that a compute-bound task takes at its safe points (a
 * script's checkpoint). {@link GoalExecutor} implements it on platform threads; an implementation
 * on virtual threads (JDK 21+) would start a thread per task, ignore the blocking calls and give
 * up its carrier in {@link #awaitTurn()}.
 */
public interface GoalThreads extends Executor, AutoCloseable {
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
