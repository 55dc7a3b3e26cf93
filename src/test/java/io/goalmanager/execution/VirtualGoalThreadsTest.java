package io.goalmanager.execution;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.testsupport.LogCapture;
import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicLong;
import java.util.function.BooleanSupplier;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

/** The goal threads on virtual threads (JDK 21+; skipped on older JDKs) and the choice between the kinds. */
class VirtualGoalThreadsTest {

    private static void assumeVirtual() {
        assumeTrue(GoalThreads.Kind.virtualAvailable(), "virtual threads need JDK 21+");
    }

    /** {@code Thread.isVirtual()} (JDK 21), reached by reflection as the project compiles for 17; false before 21. */
    private static boolean isVirtual(Thread t) {
        try {
            return (Boolean) Thread.class.getMethod("isVirtual").invoke(t);
        } catch (ReflectiveOperationException e) {
            return false;
        }
    }

    private static boolean waitFor(BooleanSupplier c, long millis) throws InterruptedException {
        long end = System.currentTimeMillis() + millis;
        while (!c.getAsBoolean()) {
            if (System.currentTimeMillis() > end) {
                return false;
            }
            Thread.sleep(5);
        }
        return true;
    }

    /** Computes until stopped, taking turns when asked, as a goal's checkpoints do. */
    private static GoalThreads.Preemptible spinner(GoalThreads threads, AtomicBoolean stop, AtomicLong progress) {
        return new GoalThreads.Preemptible() {
            @Override
            public void run() {
                while (!stop.get() && !Thread.currentThread().isInterrupted()) {
                    progress.incrementAndGet();
                    if (threads.turnRequested()) {
                        try {
                            threads.awaitTurn();
                        } catch (InterruptedException e) {
                            return;
                        }
                    }
                }
            }

            @Override
            public void requestSafePoint() {
            }
        };
    }

    @Test
    void theKindIsChosenByTheJdkUnlessForced() {
        GoalThreads.Kind auto = GoalThreads.Kind.resolve(GoalThreads.Kind.AUTO);
        assertThat(auto).isEqualTo(GoalThreads.Kind.virtualAvailable() ? GoalThreads.Kind.VIRTUAL : GoalThreads.Kind.PLATFORM);
        assertThat(GoalThreads.Kind.resolve(GoalThreads.Kind.PLATFORM)).isEqualTo(GoalThreads.Kind.PLATFORM);
        try (GoalManagerImpl gm = GoalManagerImpl.builder().goalThreadKind(GoalThreads.Kind.PLATFORM).build()) {
            assertThat(gm.getEnvironment().getExecutor()).isInstanceOf(GoalExecutor.class);
        }
        if (GoalThreads.Kind.virtualAvailable()) {
            try (GoalManagerImpl gm = GoalManagerImpl.builder().goalThreadKind(GoalThreads.Kind.VIRTUAL).build()) {
                assertThat(gm.getEnvironment().getExecutor().kind()).isEqualTo(GoalThreads.Kind.VIRTUAL);
            }
        } else {
            assertThatThrownBy(() -> GoalThreads.Kind.resolve(GoalThreads.Kind.VIRTUAL))
                    .isInstanceOf(IllegalStateException.class).hasMessageContaining("JDK 21");
        }
    }

    @Test
    void withoutBuilderOrPropertyGoalsRunOnVirtualThreadsOnJdk21AndOnThePoolOnJdk17() throws Exception {
        String before = System.getProperty(GoalThreads.KIND_PROPERTY);
        try {
            System.clearProperty(GoalThreads.KIND_PROPERTY);
            assertThat(GoalThreads.Kind.DEFAULT).isEqualTo(GoalThreads.Kind.AUTO);
            boolean jdk21 = Runtime.version().feature() >= 21;
            assertThat(GoalThreads.Kind.virtualAvailable()).isEqualTo(jdk21);
            GoalThreads.Kind expected = jdk21 ? GoalThreads.Kind.VIRTUAL : GoalThreads.Kind.PLATFORM;
            assertThat(GoalThreads.Kind.resolve(null)).isEqualTo(expected);
            try (GoalManagerImpl gm = GoalManagerImpl.builder().build()) {
                assertThat(gm.getEnvironment().getExecutor().kind()).isEqualTo(expected);
                // a task on the goal threads runs on a virtual thread exactly when the JDK has them
                java.util.concurrent.CompletableFuture<Boolean> virtual = new java.util.concurrent.CompletableFuture<>();
                gm.getEnvironment().getExecutor().execute(() -> virtual.complete(isVirtual(Thread.currentThread())));
                assertThat(virtual.get(10, TimeUnit.SECONDS)).isEqualTo(jdk21);
            }
        } finally {
            if (before != null) {
                System.setProperty(GoalThreads.KIND_PROPERTY, before);
            }
        }
    }

    @Test
    void theSystemPropertyDecidesWhenTheBuilderDoesNot() {
        String before = System.getProperty(GoalThreads.KIND_PROPERTY);
        try {
            System.setProperty(GoalThreads.KIND_PROPERTY, "platform");
            assertThat(GoalThreads.Kind.resolve(null)).isEqualTo(GoalThreads.Kind.PLATFORM);
            System.setProperty(GoalThreads.KIND_PROPERTY, "fibres");
            assertThatThrownBy(() -> GoalThreads.Kind.resolve(null)).isInstanceOf(IllegalArgumentException.class)
                    .hasMessageContaining("goalmanager.goalThreads").hasMessageContaining("'fibres'");
        } finally {
            if (before == null) {
                System.clearProperty(GoalThreads.KIND_PROPERTY);
            } else {
                System.setProperty(GoalThreads.KIND_PROPERTY, before);
            }
        }
    }

    @Test
    void tenThousandBlockedTasksRunAtOnceAndTheirThreadsEnd() throws Exception {
        assumeVirtual();
        try (VirtualGoalThreads vt = new VirtualGoalThreads("vt-block", 1_000_000)) {
            int n = 10_000;
            CountDownLatch started = new CountDownLatch(n);
            CountDownLatch release = new CountDownLatch(1);
            for (int i = 0; i < n; i++) {
                vt.execute(() -> {
                    started.countDown();
                    vt.beginBlocking();
                    try {
                        release.await();
                    } catch (InterruptedException e) {
                        Thread.currentThread().interrupt();
                    } finally {
                        vt.endBlocking();
                    }
                });
            }
            assertThat(started.await(20, TimeUnit.SECONDS)).as("every task blocked at once").isTrue();
            // each blocked task holds a thread (a runner that found no task ends or parks idle, uncounted)
            assertThat(waitFor(() -> vt.getWorkerCount() == n, 5_000)).as("a thread per blocked task").isTrue();
            release.countDown();
            assertThat(waitFor(() -> vt.getWorkerCount() == 0, 20_000)).isTrue();
        }
    }

    @Test
    void aStreamOfShortTasksRunsOnAFewThreadsNotAThreadEach() throws Exception {
        assumeVirtual();
        try (VirtualGoalThreads vt = new VirtualGoalThreads("vt-stream", 1_000_000)) {
            int n = 10_000;
            java.util.Set<Thread> used = java.util.concurrent.ConcurrentHashMap.newKeySet();
            CountDownLatch done = new CountDownLatch(n);
            for (int i = 0; i < n; i++) {
                vt.execute(() -> {
                    used.add(Thread.currentThread());
                    done.countDown();
                });
            }
            assertThat(done.await(20, TimeUnit.SECONDS)).isTrue();
            // a thread per task would be 10,000; runners take the queued tasks back to back
            assertThat(used.size()).as("threads used").isLessThan(n / 10);
            assertThat(used).allMatch(t -> t.getName().startsWith("vt-stream-") && isVirtual(t));
            assertThat(waitFor(() -> vt.getWorkerCount() == 0, 5_000)).as("idle runners do not count").isTrue();
        }
    }

    @Test
    void computeBoundTasksDoNotKeepANewOneFromRunning() throws Exception {
        assumeVirtual();
        AtomicBoolean stop = new AtomicBoolean();
        int carriers = Runtime.getRuntime().availableProcessors();
        AtomicLong[] progress = new AtomicLong[4 * carriers];
        try (VirtualGoalThreads vt = new VirtualGoalThreads("vt-busy", 1_000)) {
            for (int i = 0; i < progress.length; i++) {
                progress[i] = new AtomicLong();
                vt.execute(spinner(vt, stop, progress[i]));
            }
            assertThat(waitFor(() -> java.util.Arrays.stream(progress).allMatch(p -> p.get() > 0), 10_000))
                    .as("every compute-bound task got a turn").isTrue();
            CountDownLatch quick = new CountDownLatch(1);
            vt.execute(quick::countDown);
            assertThat(quick.await(5, TimeUnit.SECONDS)).as("a quick task runs beside them").isTrue();
            long[] before = java.util.Arrays.stream(progress).mapToLong(AtomicLong::get).toArray();
            Thread.sleep(300);
            for (int i = 0; i < progress.length; i++) {
                assertThat(progress[i].get()).as("task %d goes on in its turns", i).isGreaterThan(before[i]);
            }
        } finally {
            stop.set(true);
        }
    }

    @Test
    void beyondTheBoundTasksWaitInOrder() throws Exception {
        assumeVirtual();
        try (VirtualGoalThreads vt = new VirtualGoalThreads("vt-bound", 2)) {
            // one blocker released first: the waiting tasks then run on one thread, so the order in
            // which they run is the order in which they were taken (with two free threads two tasks
            // could record themselves either way round)
            CountDownLatch[] release = {new CountDownLatch(1), new CountDownLatch(1)};
            for (int i = 0; i < 2; i++) {
                CountDownLatch mine = release[i];
                vt.execute(() -> {
                    try {
                        mine.await();
                    } catch (InterruptedException e) {
                        Thread.currentThread().interrupt();
                    }
                });
            }
            List<Integer> order = new ArrayList<>();
            CountDownLatch after = new CountDownLatch(3);
            for (int i = 0; i < 3; i++) {
                int k = i;
                vt.execute(() -> {
                    synchronized (order) {
                        order.add(k);
                    }
                    after.countDown();
                });
            }
            assertThat(after.await(300, TimeUnit.MILLISECONDS)).as("both threads are taken").isFalse();
            assertThat(vt.getWorkerCount()).isEqualTo(2);
            release[0].countDown();
            assertThat(after.await(5, TimeUnit.SECONDS)).isTrue();
            synchronized (order) {
                assertThat(order).containsExactly(0, 1, 2);
            }
            release[1].countDown();
        }
    }

    @Test
    void aVirtualMachineErrorIsReportedAndTheThreadsGoOn() throws Exception {
        assumeVirtual();
        try (LogCapture log = LogCapture.of(GoalExecutor.class);
             VirtualGoalThreads vt = new VirtualGoalThreads("vt-error", 10)) {
            vt.execute(() -> {
                throw new OutOfMemoryError("provoked");
            });
            CountDownLatch next = new CountDownLatch(1);
            vt.execute(next::countDown);
            assertThat(next.await(5, TimeUnit.SECONDS)).isTrue();
            assertThat(waitFor(() -> log.messages().stream().anyMatch(m -> m.contains("task failed on vt-error-")), 5_000))
                    .isTrue();
        }
    }

    @Test
    void closeInterruptsEveryThreadAndRefusesNewTasks() throws Exception {
        assumeVirtual();
        VirtualGoalThreads vt = new VirtualGoalThreads("vt-close", 100);
        CountDownLatch started = new CountDownLatch(10);
        for (int i = 0; i < 10; i++) {
            vt.execute(() -> {
                started.countDown();
                try {
                    Thread.sleep(60_000);
                } catch (InterruptedException e) {
                    // close
                }
            });
        }
        assertThat(started.await(5, TimeUnit.SECONDS)).isTrue();
        vt.close();
        assertThat(vt.awaitTermination(5, TimeUnit.SECONDS)).isTrue();
        assertThat(vt.getWorkerCount()).isZero();
        assertThatThrownBy(() -> vt.execute(() -> { })).isInstanceOf(java.util.concurrent.RejectedExecutionException.class);
    }
}
