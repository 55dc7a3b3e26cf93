package io.goalmanager.execution;

import org.junit.jupiter.api.Test;

import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

class GoalExecutorTest {

    private static long liveThreads(String prefix) {
        return Thread.getAllStackTraces().keySet().stream()
                .filter(t -> t.getName().startsWith(prefix) && t.isAlive()).count();
    }

    @Test
    void runsManyShortTasksOnTheCoreWorkersOnly() throws Exception {
        try (GoalExecutor ex = new GoalExecutor("gx-short", 2, 100, 1 << 20)) {
            int n = 20_000;
            CountDownLatch done = new CountDownLatch(n);
            for (int i = 0; i < n; i++) {
                ex.execute(done::countDown);
            }
            assertThat(done.await(10, TimeUnit.SECONDS)).isTrue();
            assertThat(ex.getWorkerCount()).isLessThanOrEqualTo(2);
        }
    }

    @Test
    void startsSparesWhileWorkersBlockSoBlockedTasksDoNotQueue() throws Exception {
        try (GoalExecutor ex = new GoalExecutor("gx-block", 2, 1_000, 1 << 20)) {
            int n = 200;
            CountDownLatch allStarted = new CountDownLatch(n);
            CountDownLatch release = new CountDownLatch(1);
            for (int i = 0; i < n; i++) {
                ex.execute(() -> {
                    allStarted.countDown();
                    ex.beginBlocking();
                    try {
                        release.await();
                    } catch (InterruptedException e) {
                        Thread.currentThread().interrupt();
                    } finally {
                        ex.endBlocking();
                    }
                });
            }
            // every task is blocked at once: only possible with spare workers
            assertThat(allStarted.await(10, TimeUnit.SECONDS)).isTrue();
            assertThat(ex.getWorkerCount()).isBetween(n, n + 5);
            release.countDown();
        }
    }

    @Test
    void aThrowingTaskDoesNotKillItsWorker() throws Exception {
        try (GoalExecutor ex = new GoalExecutor("gx-throw", 1, 1, 1 << 20)) {
            AtomicInteger after = new AtomicInteger();
            CountDownLatch done = new CountDownLatch(1);
            ex.execute(() -> {
                throw new IllegalStateException("boom (expected by the test)");
            });
            ex.execute(() -> {
                after.incrementAndGet();
                done.countDown();
            });
            assertThat(done.await(5, TimeUnit.SECONDS)).isTrue();
            assertThat(after.get()).isEqualTo(1);
            assertThat(ex.getWorkerCount()).isEqualTo(1);
        }
    }

    @Test
    void closeEndsEveryThreadAndRefusesNewTasks() throws Exception {
        GoalExecutor ex = new GoalExecutor("gx-close", 2, 50, 1 << 20);
        CountDownLatch started = new CountDownLatch(10);
        for (int i = 0; i < 10; i++) {
            ex.execute(() -> {
                started.countDown();
                ex.beginBlocking();
                try {
                    Thread.sleep(60_000);
                } catch (InterruptedException e) {
                    // close interrupts
                } finally {
                    ex.endBlocking();
                }
            });
        }
        assertThat(started.await(5, TimeUnit.SECONDS)).isTrue();
        ex.close();
        assertThat(ex.awaitTermination(5, TimeUnit.SECONDS)).isTrue();
        assertThat(liveThreads("gx-close-")).isZero();
        assertThatThrownBy(() -> ex.execute(() -> { })).isInstanceOf(java.util.concurrent.RejectedExecutionException.class);
    }
}
