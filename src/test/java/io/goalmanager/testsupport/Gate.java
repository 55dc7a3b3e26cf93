package io.goalmanager.testsupport;

import io.goalmanager.annotations.Action;

import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;

/**
 * A primitive {@code pass(name)} that blocks until the test opens the gate of that name, so that a
 * test can act (suspend, cancel, change the belief) while a goal is known to be at that point,
 * whatever the load of the machine. An interrupt (a cancel) ends the wait.
 */
public class Gate {
    private final Map<String, CountDownLatch> reached = new ConcurrentHashMap<>();
    private final Map<String, CountDownLatch> open = new ConcurrentHashMap<>();

    private CountDownLatch reachedLatch(String name) {
        return reached.computeIfAbsent(name, k -> new CountDownLatch(1));
    }

    private CountDownLatch openLatch(String name) {
        return open.computeIfAbsent(name, k -> new CountDownLatch(1));
    }

    @Action
    public void pass(String name) throws InterruptedException {
        reachedLatch(name).countDown();
        if (!openLatch(name).await(10, TimeUnit.SECONDS)) {
            throw new IllegalStateException("gate " + name + " never opened");
        }
    }

    /** Waits until a goal reached the gate. */
    public boolean awaitReached(String name, long millis) {
        try {
            return reachedLatch(name).await(millis, TimeUnit.MILLISECONDS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return false;
        }
    }

    public void open(String name) {
        openLatch(name).countDown();
    }
}
