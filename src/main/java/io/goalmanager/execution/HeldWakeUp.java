package io.goalmanager.execution;

import java.util.concurrent.Executor;
import java.util.concurrent.RejectedExecutionException;

/**
 * The goal pool's wake-up of a worker, handed to a caller's loop to run ({@link
 * GoalThreads#execute(Runnable, Executor)}): at most one is held at a time, and it does for every
 * task given before it runs. The ticker looks at it every tick while tasks wait, and does one still
 * held at two looks in a row (the same one), so that a loop that dropped it (a server stopping)
 * delays its tasks by a tick or two, not for ever.
 */
final class HeldWakeUp {
    private final Runnable wake;
    private final Runnable run = this::run;
    private volatile boolean held;
    /** Wake-ups handed on so far (for the ticker's look; racy counts are fine). */
    private volatile int handOffs;
    private int seenByTicker; // the ticker's own

    /** {@code wake}: what the wake-up does when it runs. */
    HeldWakeUp(Runnable wake) {
        this.wake = wake;
    }

    /** Whether a wake-up was handed on and has not run yet: a task given now starts when it runs. */
    boolean isHeld() {
        return held;
    }

    /** Hands a wake-up to {@code loop} to run; done at once when the loop refuses it. */
    void handTo(Executor loop) {
        held = true;
        handOffs++;
        try {
            loop.execute(run);
        } catch (RejectedExecutionException e) {
            run();
        }
    }

    /** The ticker's look: runs a wake-up held since its last look. */
    void tick() {
        if (!held) {
            return;
        }
        int n = handOffs;
        if (n == seenByTicker) {
            run();
        }
        seenByTicker = n;
    }

    private void run() {
        // cleared before the wake-up: a task given after this sees no held wake-up and hands on a new one
        held = false;
        wake.run();
    }
}
