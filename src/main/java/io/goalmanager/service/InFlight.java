package io.goalmanager.service;

import java.util.concurrent.atomic.AtomicInteger;

/** Counts requests not yet answered, so that stopping can wait for them (bounded). */
final class InFlight {
    // an atomic, not a monitor: every request passes here twice, waiting happens only when stopping
    private final AtomicInteger count = new AtomicInteger();

    void begin() {
        count.incrementAndGet();
    }

    void end() {
        count.decrementAndGet();
    }

    int count() {
        return count.get();
    }

    /** Waits until no request is in flight or {@code millis} pass; true when none is left. */
    boolean awaitIdle(long millis) throws InterruptedException {
        long deadline = System.currentTimeMillis() + millis;
        while (count.get() > 0) {
            if (System.currentTimeMillis() >= deadline) {
                return false;
            }
            Thread.sleep(5);
        }
        return true;
    }
}
