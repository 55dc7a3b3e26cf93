package io.goalmanager.remote;

/**
 * A call running in a component for a remote Goal Manager: the thread to interrupt when it is
 * cancelled, and whether it is paused. Interrupts reach the thread only while the call runs on
 * it, never a later task of the same pool thread.
 */
final class RunningCall {
    private final long id;
    private final long goalId;
    private Thread thread;
    private boolean cancelled;
    private boolean paused;

    RunningCall(long id, long goalId) {
        this.id = id;
        this.goalId = goalId;
    }

    long id() {
        return id;
    }

    long goalId() {
        return goalId;
    }

    synchronized void begin() {
        thread = Thread.currentThread();
        if (cancelled) {
            thread.interrupt();
        }
    }

    /** Ends the call on this thread: no interrupt reaches it afterwards, a pending one is cleared. */
    synchronized void end() {
        thread = null;
        Thread.interrupted();
    }

    synchronized void cancel() {
        cancelled = true;
        notifyAll();
        if (thread != null) {
            thread.interrupt();
        }
    }

    synchronized boolean isCancelled() {
        return cancelled;
    }

    synchronized void pause(boolean pause) {
        paused = pause;
        notifyAll();
    }

    synchronized boolean isPaused() {
        return paused;
    }

    synchronized void awaitNotPaused() throws InterruptedException {
        while (paused && !cancelled) {
            wait();
        }
        if (cancelled || Thread.interrupted()) {
            throw new InterruptedException("call " + id + " was cancelled");
        }
    }
}
