package io.goalmanager.execution;

import org.junit.jupiter.api.Test;

import io.goalmanager.testsupport.LiveThreads;
import io.goalmanager.testsupport.LogCapture;

import java.util.Arrays;
import java.util.Map;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicLong;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

class GoalExecutorTest {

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
        try (LogCapture log = LogCapture.of(GoalExecutor.class);
             GoalExecutor ex = new GoalExecutor("gx-throw", 1, 1, 1 << 20)) {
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
            assertThat(log.messages()).containsExactly("ERROR task failed on gx-throw-1");
        }
    }

    @Test
    void aVirtualMachineErrorDoesNotKillItsWorkerEither() throws Exception {
        try (LogCapture log = LogCapture.of(GoalExecutor.class);
             GoalExecutor ex = new GoalExecutor("gx-vme", 1, 1, 1 << 20)) {
            CountDownLatch done = new CountDownLatch(1);
            ex.execute(() -> {
                throw new OutOfMemoryError("simulated (expected by the test)");
            });
            ex.execute(done::countDown);
            assertThat(done.await(5, TimeUnit.SECONDS)).isTrue();
            assertThat(ex.getWorkerCount()).isEqualTo(1);
            assertThat(log.messages()).containsExactly("ERROR task failed on gx-vme-1");
        }
    }

    /** A task that computes until told to stop, never blocking; at each step a safe point when it can be preempted. */
    private static Runnable spinner(GoalExecutor ex, AtomicBoolean stop, AtomicLong progress, AtomicInteger running,
                                    boolean preemptible) {
        Runnable body = () -> {
            running.incrementAndGet();
            try {
                while (!stop.get() && !Thread.currentThread().isInterrupted()) {
                    progress.incrementAndGet();
                    if (ex.turnRequested()) {
                        running.decrementAndGet();
                        try {
                            ex.awaitTurn();
                        } catch (InterruptedException e) {
                            return;
                        } finally {
                            running.incrementAndGet();
                        }
                    }
                }
            } finally {
                running.decrementAndGet();
            }
        };
        if (!preemptible) {
            return body;
        }
        return new GoalThreads.Preemptible() {
            @Override
            public void run() {
                body.run();
            }

            @Override
            public void requestSafePoint() {
                // the spinner looks at every step
            }
        };
    }

    @Test
    void computeBoundTasksDoNotKeepWaitingTasksFromStarting() throws Exception {
        for (boolean preemptible : new boolean[] {false, true}) {
            AtomicBoolean stop = new AtomicBoolean();
            try (GoalExecutor ex = new GoalExecutor("gx-busy", 2, 100, 1 << 20)) {
                for (int i = 0; i < 8; i++) {
                    ex.execute(spinner(ex, stop, new AtomicLong(), new AtomicInteger(), preemptible));
                }
                CountDownLatch quick = new CountDownLatch(1);
                long t0 = System.nanoTime();
                ex.execute(quick::countDown);
                // a few time slices of 10 ms are expected; 1 s is the requirement
                assertThat(quick.await(1, TimeUnit.SECONDS)).as("preemptible: %s", preemptible).isTrue();
                assertThat((System.nanoTime() - t0) / 1_000_000).isLessThan(1_000);
                assertThat(ex.getWorkerCount()).isBetween(9, 12);
            } finally {
                stop.set(true);
            }
        }
    }

    @Test
    void computeBoundTasksTakeTurnsAndEachMakesProgress() throws Exception {
        AtomicBoolean stop = new AtomicBoolean();
        AtomicInteger running = new AtomicInteger();
        AtomicLong[] progress = new AtomicLong[8];
        try (GoalExecutor ex = new GoalExecutor("gx-turns", 2, 100, 1 << 20)) {
            for (int i = 0; i < progress.length; i++) {
                progress[i] = new AtomicLong();
                ex.execute(spinner(ex, stop, progress[i], running, true));
            }
            assertThat(waitFor(() -> Arrays.stream(progress).allMatch(p -> p.get() > 0), 5_000)).isTrue();
            Thread.sleep(300);
            long[] before = Arrays.stream(progress).mapToLong(AtomicLong::get).toArray();
            int[] turns = sampleRunning(running, 2);
            int samples = turns[1];
            int withinTurns = turns[0];
            // every task goes on in its turns (waited for: on a loaded machine a turn can come late)
            assertThat(waitFor(() -> progressedBeyond(progress, before), 10_000)).as("each task went on").isTrue();
            // 8 compute-bound tasks, 2 turns: mostly 2 run at once (a turn is handed on within a tick;
            // a task asked for its turn while the machine has descheduled it counts as running until
            // it runs again, so a loaded machine sees 3 now and then: "mostly" is more than half)
            assertThat(withinTurns).as("samples with at most 2 running, of %d", samples).isGreaterThan(samples / 2);
        } finally {
            stop.set(true);
        }
    }

    @Test
    void aSpareThatTurnsOutComputeBoundTakesTurnsToo() throws Exception {
        AtomicBoolean stop = new AtomicBoolean();
        AtomicInteger running = new AtomicInteger();
        AtomicLong[] progress = new AtomicLong[3];
        try (GoalExecutor ex = new GoalExecutor("gx-spare", 2, 100, 1 << 20)) {
            // three compute-bound tasks, two turns: the third waits for a thread until one of the
            // first two is marked compute-bound; the spare started for it takes it, and then nothing
            // waits. The spare's task (and the other unmarked one) must still be marked and take turns.
            for (int i = 0; i < progress.length; i++) {
                progress[i] = new AtomicLong();
                ex.execute(spinner(ex, stop, progress[i], running, true));
            }
            assertThat(waitFor(() -> Arrays.stream(progress).allMatch(p -> p.get() > 0), 5_000)).isTrue();
            Thread.sleep(500); // marked after a few slices of 10 ms
            int[] turns = sampleRunning(running, 2);
            int samples = turns[1];
            int withinTurns = turns[0];
            // unmarked, all three would run at once in every sample; taking turns, mostly two do
            assertThat(withinTurns).as("samples with at most 2 running, of %d", samples).isGreaterThan(samples / 2);
            long[] before = Arrays.stream(progress).mapToLong(AtomicLong::get).toArray();
            assertThat(waitFor(() -> progressedBeyond(progress, before), 10_000)).as("each task went on").isTrue();
        } finally {
            stop.set(true);
        }
    }

    @Test
    void tasksThatNeverComeToASafePointDoNotHoldTheTurns() throws Exception {
        AtomicBoolean stop = new AtomicBoolean();
        AtomicLong[] progress = new AtomicLong[4];
        try (GoalExecutor ex = new GoalExecutor("gx-stuck", 2, 100, 1 << 20)) {
            // two preemptible tasks stuck in one long step (a sleep not announced as blocking)
            for (int i = 0; i < 2; i++) {
                ex.execute(new GoalThreads.Preemptible() {
                    @Override
                    public void run() {
                        while (!stop.get() && !Thread.currentThread().isInterrupted()) {
                            Thread.onSpinWait();
                        }
                    }

                    @Override
                    public void requestSafePoint() {
                    }
                });
            }
            for (int i = 0; i < progress.length; i++) {
                progress[i] = new AtomicLong();
                ex.execute(spinner(ex, stop, progress[i], new AtomicInteger(), true));
            }
            Thread.sleep(500); // every task marked compute-bound, the turns handed on
            long[] before = Arrays.stream(progress).mapToLong(AtomicLong::get).toArray();
            // every task still gets turns (waited for: on a loaded machine a turn can come late)
            assertThat(waitFor(() -> progressedBeyond(progress, before), 10_000)).as("each task still gets turns").isTrue();
        } finally {
            stop.set(true);
        }
    }

    @Test
    void anInterruptEndsTheWaitForATurn() throws Exception {
        AtomicBoolean stop = new AtomicBoolean();
        try (GoalExecutor ex = new GoalExecutor("gx-wake", 1, 10, 1 << 20)) {
            AtomicInteger running = new AtomicInteger();
            for (int i = 0; i < 3; i++) {
                ex.execute(spinner(ex, stop, new AtomicLong(), running, true));
            }
            assertThat(waitFor(() -> LiveThreads.named("gx-wake-").size() >= 4, 5_000)).isTrue(); // 3 workers and the ticker
            // with one turn, the others wait for theirs; interrupted, a wait ends (the spinner returns)
            // one seen waiting for its turn (in awaitTurn, not an idle worker parked for a task): once
            // interrupted, its wait ends and its spinner returns, and its worker goes back to the pool.
            // (Only one: with one task ended, the other two may both run, the one not yet marked
            // compute-bound beside the turn's holder, since no task waits that the turns would serve.)
            Thread waiter = null;
            long end = System.currentTimeMillis() + 10_000;
            while (waiter == null && System.currentTimeMillis() < end) {
                for (Map.Entry<Thread, StackTraceElement[]> e : Thread.getAllStackTraces().entrySet()) {
                    if (waiter == null && e.getKey().getName().startsWith("gx-wake-") && inAwaitTurn(e.getValue())) {
                        waiter = e.getKey();
                    }
                }
                Thread.sleep(1);
            }
            assertThat(waiter).as("a worker waiting for its turn").isNotNull();
            waiter.interrupt();
            Thread interrupted = waiter;
            assertThat(waitFor(() -> !runsASpinner(interrupted), 5_000)).as("its spinner returned").isTrue();
        } finally {
            stop.set(true);
        }
    }

    @Test
    void beyondTheBoundTasksWaitForAFreeThread() throws Exception {
        AtomicBoolean stop = new AtomicBoolean();
        try (GoalExecutor ex = new GoalExecutor("gx-bound", 2, 3, 1 << 20)) {
            AtomicBoolean stopOne = new AtomicBoolean();
            ex.execute(spinner(ex, stopOne, new AtomicLong(), new AtomicInteger(), true));
            ex.execute(spinner(ex, stop, new AtomicLong(), new AtomicInteger(), true));
            ex.execute(spinner(ex, stop, new AtomicLong(), new AtomicInteger(), true));
            CountDownLatch quick = new CountDownLatch(1);
            ex.execute(quick::countDown);
            assertThat(quick.await(300, TimeUnit.MILLISECONDS)).as("every thread is taken").isFalse();
            assertThat(ex.getWorkerCount()).isEqualTo(3);
            stopOne.set(true);
            assertThat(quick.await(5, TimeUnit.SECONDS)).isTrue();
        } finally {
            stop.set(true);
        }
    }

    @Test
    void theTickerSleepsWhileNothingWaits() throws Exception {
        try (GoalExecutor ex = new GoalExecutor("gx-idle", 2, 10, 1 << 20)) {
            CountDownLatch done = new CountDownLatch(1);
            ex.execute(done::countDown);
            assertThat(done.await(5, TimeUnit.SECONDS)).isTrue();
            // an idle Goal Manager costs no wake-ups: the ticker parks without a timeout once nothing has waited for 50 ms
            assertThat(waitFor(() -> Thread.getAllStackTraces().keySet().stream()
                    .anyMatch(t -> t.getName().equals("gx-idle-ticker") && t.getState() == Thread.State.WAITING), 5_000))
                    .isTrue();
            CountDownLatch again = new CountDownLatch(1);
            ex.execute(again::countDown);
            assertThat(again.await(5, TimeUnit.SECONDS)).isTrue();
        }
    }

    @Test
    void aBurstGivenWithAWakeUpHandsOnOneWakeUpThatStartsEveryTaskOfIt() throws Exception {
        try (GoalExecutor ex = new GoalExecutor("gx-held", 2, 10, 1 << 20)) {
            parkBothWorkers(ex, "gx-held");
            java.util.List<Runnable> handedOn = new java.util.concurrent.CopyOnWriteArrayList<>();
            CountDownLatch done = new CountDownLatch(5);
            for (int i = 0; i < 5; i++) {
                ex.execute(done::countDown, handedOn::add);
            }
            assertThat(handedOn).hasSize(1); // one wake-up for the whole burst
            handedOn.get(0).run();
            assertThat(done.await(5, TimeUnit.SECONDS)).isTrue();

            parkBothWorkers(ex, "gx-held");
            CountDownLatch next = new CountDownLatch(1);
            ex.execute(next::countDown, handedOn::add);
            assertThat(handedOn).hasSize(2); // the next burst hands on a wake-up of its own
            handedOn.get(1).run();
            assertThat(next.await(5, TimeUnit.SECONDS)).isTrue();
        }
    }

    @Test
    void aBurstOfLongTasksGivenWithAWakeUpStillSpreadsOverTheParkedWorkers() throws Exception {
        try (GoalExecutor ex = new GoalExecutor("gx-spread", 2, 10, 1 << 20)) {
            // two workers, then both parked
            java.util.concurrent.CyclicBarrier both = new java.util.concurrent.CyclicBarrier(2);
            CountDownLatch started = new CountDownLatch(2);
            for (int i = 0; i < 2; i++) {
                ex.execute(() -> {
                    await(both);
                    started.countDown();
                });
            }
            assertThat(started.await(5, TimeUnit.SECONDS)).isTrue();
            parkBothWorkers(ex, "gx-spread");
            assertThat(ex.getWorkerCount()).isEqualTo(2);

            // each task runs until the other runs beside it: one worker alone would never end them
            java.util.List<Runnable> handedOn = new java.util.concurrent.CopyOnWriteArrayList<>();
            java.util.concurrent.CyclicBarrier together = new java.util.concurrent.CyclicBarrier(2);
            CountDownLatch done = new CountDownLatch(2);
            for (int i = 0; i < 2; i++) {
                ex.execute(() -> {
                    if (await(together)) {
                        done.countDown();
                    }
                }, handedOn::add);
            }
            handedOn.get(0).run(); // at once: the ticker does a wake-up held for longer itself
            assertThat(handedOn).hasSize(1);
            assertThat(done.await(5, TimeUnit.SECONDS)).isTrue();
        }
    }

    private static boolean await(java.util.concurrent.CyclicBarrier b) {
        try {
            b.await(5, TimeUnit.SECONDS);
            return true;
        } catch (Exception e) {
            return false;
        }
    }

    @Test
    void aWakeUpDroppedOrRefusedDoesNotStrandItsTasks() throws Exception {
        try (GoalExecutor ex = new GoalExecutor("gx-drop", 2, 10, 1 << 20)) {
            parkBothWorkers(ex, "gx-drop");
            CountDownLatch dropped = new CountDownLatch(3);
            for (int i = 0; i < 3; i++) {
                ex.execute(dropped::countDown, wake -> { }); // a server stopping: the wake-up never runs
            }
            // the ticker finds the wake-up still held a tick later and does it
            assertThat(dropped.await(5, TimeUnit.SECONDS)).isTrue();

            parkBothWorkers(ex, "gx-drop");
            CountDownLatch refused = new CountDownLatch(1);
            ex.execute(refused::countDown, wake -> {
                throw new java.util.concurrent.RejectedExecutionException("stopped");
            });
            assertThat(refused.await(5, TimeUnit.SECONDS)).isTrue(); // refused: woken at once
        }
    }

    /** Runs a task, then waits until every worker has parked (none spins or runs). */
    private static void parkBothWorkers(GoalExecutor ex, String name) throws InterruptedException {
        CountDownLatch ran = new CountDownLatch(1);
        ex.execute(ran::countDown);
        assertThat(ran.await(5, TimeUnit.SECONDS)).isTrue();
        assertThat(waitFor(() -> Thread.getAllStackTraces().keySet().stream()
                .filter(t -> t.getName().matches(java.util.regex.Pattern.quote(name) + "-\\d+"))
                .filter(t -> t.getState() == Thread.State.WAITING).count() == ex.getWorkerCount(), 5_000))
                .isTrue();
    }

    private static boolean inAwaitTurn(StackTraceElement[] stack) {
        return java.util.Arrays.stream(stack).anyMatch(f -> f.getMethodName().equals("awaitTurn"));
    }

    private static boolean runsASpinner(Thread t) {
        return java.util.Arrays.stream(t.getStackTrace()).anyMatch(f -> f.getMethodName().startsWith("lambda$spinner"));
    }

    /** Samples {@code running} every 5 ms for a second: {samples with at most {@code max} running, samples}. */
    private static int[] sampleRunning(AtomicInteger running, int max) throws InterruptedException {
        int samples = 0;
        int within = 0;
        for (long end = System.currentTimeMillis() + 1_000; System.currentTimeMillis() < end; samples++) {
            if (running.get() <= max) {
                within++;
            }
            Thread.sleep(5);
        }
        return new int[] {within, samples};
    }

    private static boolean progressedBeyond(AtomicLong[] progress, long[] before) {
        for (int i = 0; i < progress.length; i++) {
            if (progress[i].get() <= before[i]) {
                return false;
            }
        }
        return true;
    }

    private static boolean waitFor(java.util.function.BooleanSupplier c, long millis) throws InterruptedException {
        long end = System.currentTimeMillis() + millis;
        while (!c.getAsBoolean()) {
            if (System.currentTimeMillis() > end) {
                return false;
            }
            Thread.sleep(5);
        }
        return true;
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
        assertThat(LiveThreads.named("gx-close-")).isEmpty();
        assertThatThrownBy(() -> ex.execute(() -> { })).isInstanceOf(java.util.concurrent.RejectedExecutionException.class);
    }
}
