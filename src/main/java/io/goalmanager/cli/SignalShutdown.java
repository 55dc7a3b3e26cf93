package io.goalmanager.cli;

import java.io.PrintStream;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;

/**
 * Turns SIGTERM and SIGINT into an orderly stop. The JVM runs shutdown hooks on a signal and exits as
 * soon as they return, so the hook only raises the flag, then waits (bounded) for the main thread to
 * stop things in order and hand back its exit code, and exits with that code: 0 rather than the
 * 143/130 a signal would otherwise give.
 */
final class SignalShutdown implements AutoCloseable {
    /** How long the hook waits for the main thread before exiting anyway. */
    static final long HOOK_WAIT_MILLIS = 30_000;

    private final CountDownLatch requested = new CountDownLatch(1);
    private final CountDownLatch finished = new CountDownLatch(1);
    private final Thread hook;
    private final PrintStream err;
    private volatile Runnable onSignal = () -> { };
    private volatile int exitCode;
    private volatile boolean signalled;

    SignalShutdown(PrintStream err) {
        this.err = err;
        this.hook = new Thread(this::onShutdown, "gm-shutdown");
        Runtime.getRuntime().addShutdownHook(hook);
    }

    /** What the hook does at once (on its own thread), e.g. cancelling goals a -once run waits for. */
    void onSignal(Runnable r) {
        this.onSignal = r;
    }

    /** True once a signal (or System.exit elsewhere) started the shutdown. */
    boolean signalled() {
        return signalled;
    }

    /** Waits until a signal comes. */
    void await() throws InterruptedException {
        requested.await();
    }

    /** The latch {@link #await()} waits on: counting it down stops the run without a signal (the editor window was closed). */
    CountDownLatch stopLatch() {
        return requested;
    }

    /** The main thread is done: the hook (if running) exits with {@code code}. */
    void done(int code) {
        exitCode = code;
        finished.countDown();
    }

    private void onShutdown() {
        signalled = true;
        requested.countDown();
        try {
            onSignal.run();
        } catch (RuntimeException e) {
            err.println("goal-manager: " + e);
        }
        try {
            if (!finished.await(HOOK_WAIT_MILLIS, TimeUnit.MILLISECONDS)) {
                err.println("goal-manager: stopping took longer than " + HOOK_WAIT_MILLIS + " ms: exiting anyway");
                exitCode = 1;
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        System.out.flush();
        System.err.flush();
        err.flush();
        // returning would exit with 128+signal; the stop was orderly, so exit with the main thread's code
        Runtime.getRuntime().halt(exitCode);
    }

    /** Removes the hook when the run ended without a signal. */
    @Override
    public void close() {
        if (signalled) {
            return;
        }
        try {
            Runtime.getRuntime().removeShutdownHook(hook);
        } catch (IllegalStateException e) {
            // the JVM is already shutting down: the hook runs and waits for done()
        }
    }
}
