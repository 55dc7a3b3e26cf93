package io.goalmanager.goal;

import io.goalmanager.testsupport.Gate;
import io.goalmanager.testsupport.ScriptRun;
import io.goalmanager.testsupport.ScriptRun.Outcome;
import io.goalmanager.testsupport.TestRobot;
import org.junit.jupiter.api.Disabled;
import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;

import static org.assertj.core.api.Assertions.assertThat;

/** Cancel, suspend and resume from other threads, on pending and active goals (docs/semantics.md#goal-control). */
class GoalControlTest {
    private final TestRobot robot = new TestRobot();
    private final Gate gate = new Gate();

    private ScriptRun start() {
        return ScriptRun.with().resource("asl/goal/control.asl").component(robot).component(gate).start();
    }

    private static List<String> steps(int from, int to) {
        List<String> out = new ArrayList<>();
        for (int i = from; i < to; i++) {
            out.add("step " + i);
        }
        return out;
    }

    private static final int WORKERS = Math.max(2, Runtime.getRuntime().availableProcessors());

    /** A Goal Manager with as many goal threads as core workers, so that busy goals can hold them all. */
    private ScriptRun startBounded() {
        return ScriptRun.with().resource("asl/goal/control.asl").component(robot).component(gate)
                .configure(b -> b.goalThreads(WORKERS)).start();
    }

    /**
     * Fills every goal thread with busy goals (of a Goal Manager from {@link #startBounded()}: with the
     * default bound, goals behind busy ones get threads of their own after a time slice).
     */
    private static List<Long> fillPool(ScriptRun run) {
        List<Long> spinners = new ArrayList<>();
        for (int i = 0; i < WORKERS; i++) {
            long id = run.submit("spin()");
            spinners.add(id);
        }
        for (long id : spinners) {
            assertThat(run.awaitStatus(id, GoalStatus.ACTIVE, 5_000)).isTrue();
        }
        return spinners;
    }

    private static void cancelAll(ScriptRun run, List<Long> ids) {
        for (long id : ids) {
            run.gm().cancelGoal(id);
        }
        for (long id : ids) {
            assertThat(run.join(id, 5_000).status()).isEqualTo(GoalStatus.CANCELED);
        }
    }

    // ------------------------------------------------------------------ cancel

    @Test
    void cancellingAnActiveGoalStopsItPromptlyAndRunsFinallyFirst() {
        try (ScriptRun run = start()) {
            List<String> messagesAtCancel = new CopyOnWriteArrayList<>();
            run.gm().addGoalListener(g -> {
                if (g.status() == GoalStatus.CANCELED) {
                    messagesAtCancel.addAll(run.messages(g.id()));
                }
            });
            long id = run.submit("sleepWithFinally()");
            assertThat(run.awaitMessage("sleeping", 5_000)).isTrue();
            long t0 = System.nanoTime();
            assertThat(CompletableFuture.supplyAsync(() -> run.gm().cancelGoal(id)).join()).isTrue();
            Outcome o = run.join(id, 5_000);
            assertThat((System.nanoTime() - t0) / 1_000_000).isLessThan(1_000);
            assertThat(o.status()).isEqualTo(GoalStatus.CANCELED);
            assertThat(o.actionStatus()).isEqualTo(ActionStatus.CANCEL);
            assertThat(o.messages()).containsExactly("sleeping", "finally ran");
            assertThat(ScriptRun.await(() -> !messagesAtCancel.isEmpty(), 2_000)).isTrue();
            assertThat(messagesAtCancel).as("finally ran before the goal was CANCELED")
                    .containsExactly("sleeping", "finally ran");
        }
    }

    @Test
    void everyEnclosingFinallyRunsOnCancel() {
        try (ScriptRun run = start()) {
            long id = run.submit("nestedFinally()");
            assertThat(run.awaitMessage("sleeping", 5_000)).isTrue();
            run.gm().cancelGoal(id);
            Outcome o = run.join(id, 5_000);
            assertThat(o.status()).isEqualTo(GoalStatus.CANCELED);
            assertThat(o.messages()).containsExactly("sleeping", "finally ran", "outer finally ran");
        }
    }

    @Test
    void cancellingAPendingGoalMeansItNeverRuns() {
        try (ScriptRun run = startBounded()) {
            List<Long> spinners = fillPool(run);
            long id = run.submit("firstStepLogs()");
            assertThat(run.gm().getGoalStatus(id)).isEqualTo(GoalStatus.PENDING);
            assertThat(run.gm().getActionStatus(id)).isEqualTo(ActionStatus.INITIALIZED);
            assertThat(run.gm().cancelGoal(id)).isTrue();
            assertThat(run.gm().getGoalStatus(id)).isEqualTo(GoalStatus.CANCELED);
            cancelAll(run, spinners);
            // a worker is free now: the cancelled goal must still not run
            assertThat(run.goal("quick()").messages()).containsExactly("quick ran");
            assertThat(run.join(id, 100).status()).isEqualTo(GoalStatus.CANCELED);
            assertThat(run.messages(id)).isEmpty();
        }
    }

    @Test
    void aCancelRightAfterSubmitIsNeverLost() {
        try (ScriptRun run = start()) {
            for (int i = 0; i < 100; i++) {
                long id = run.submit("firstStepLogs()");
                assertThat(run.gm().cancelGoal(id)).isTrue();
                // firstStepLogs sleeps 5 s in its second step: a goal that ignored the cancel is still ACTIVE
                Outcome o = run.join(id, 1_500);
                assertThat(o.status()).as("iteration %d: %s", i, o).isEqualTo(GoalStatus.CANCELED);
            }
        }
    }

    @Test
    void aSuspendRightAfterSubmitIsNeverLost() {
        try (ScriptRun run = start()) {
            for (int i = 0; i < 100; i++) {
                long id = run.submit("steps(self,3)");
                assertThat(run.gm().suspendGoal(id)).isTrue();
                // three steps of 40 ms: a goal that ignored the suspend has ended by now
                Outcome o = run.join(id, 400);
                assertThat(o.status()).as("iteration %d: %s", i, o).isIn(GoalStatus.PENDING, GoalStatus.SUSPENDED,
                        GoalStatus.ACTIVE);
                assertThat(o.messages()).as("iteration %d", i).doesNotContain("steps done");
                run.gm().cancelGoal(id);
                assertThat(run.join(id, 2_000).status()).isEqualTo(GoalStatus.CANCELED);
            }
        }
    }

    @Test
    void cancelInterruptsARunningPrimitive() {
        try (ScriptRun run = start()) {
            long id = run.submit("longWork()");
            assertThat(robot.awaitWorkStarted(5_000)).isTrue();
            long t0 = System.nanoTime();
            run.gm().cancelGoal(id);
            assertThat(run.join(id, 5_000).status()).isEqualTo(GoalStatus.CANCELED);
            assertThat((System.nanoTime() - t0) / 1_000_000).isLessThan(1_000);
            long deadline = System.currentTimeMillis() + 2_000;
            while (!robot.workInterrupted && System.currentTimeMillis() < deadline) {
                ScriptRun.sleep(10);
            }
            assertThat(robot.workInterrupted).isTrue();
            assertThat(robot.workFinished).isFalse();
        }
    }

    @Test
    void cancelStopsAsyncBlocksToo() {
        try (ScriptRun run = start()) {
            long id = run.submit("asyncSleepers()");
            assertThat(run.awaitMessage("asyncs started", 5_000)).isTrue();
            long t0 = System.nanoTime();
            run.gm().cancelGoal(id);
            assertThat(run.join(id, 5_000).status()).isEqualTo(GoalStatus.CANCELED);
            assertThat((System.nanoTime() - t0) / 1_000_000).isLessThan(1_000);
            ScriptRun.sleep(100);
            assertThat(run.messages()).containsExactly("asyncs started");
        }
    }

    @Test
    void cancellingAGoalWaitingForALockLeavesTheHolderAlone() {
        try (ScriptRun run = start()) {
            long holder = run.submit("gatedLock()");
            assertThat(gate.awaitReached("door", 5_000)).isTrue();
            long waiter = run.submit("waitLock()");
            assertThat(run.awaitMessage("waiting for door", 5_000)).isTrue();
            ScriptRun.sleep(50);
            run.gm().cancelGoal(waiter);
            assertThat(run.join(waiter, 1_000).status()).isEqualTo(GoalStatus.CANCELED);
            assertThat(run.gm().getGoalStatus(holder)).isEqualTo(GoalStatus.ACTIVE);
            gate.open("door");
            assertThat(run.join(holder, 5_000).status()).isEqualTo(GoalStatus.SUCCEEDED);
            assertThat(run.messages()).containsExactly("holding door", "waiting for door", "released door");
            // and the lock is free again
            assertThat(run.goal("holdLock(self,10)").status()).isEqualTo(GoalStatus.SUCCEEDED);
        }
    }

    // ------------------------------------------------------------------ suspend and resume

    @Test
    void aSuspendedGoalStopsBeforeItsNextStepAndResumesWhereItWas() {
        try (ScriptRun run = start()) {
            long id = run.submit("gatedSteps(self,10)");
            assertThat(gate.awaitReached("g", 5_000)).isTrue();
            assertThat(CompletableFuture.supplyAsync(() -> run.gm().suspendGoal(id)).join()).isTrue();
            gate.open("g");
            assertThat(run.awaitStatus(id, GoalStatus.SUSPENDED, 2_000)).isTrue();
            assertThat(run.gm().getActionStatus(id)).isEqualTo(ActionStatus.SUSPEND);
            ScriptRun.sleep(300);
            assertThat(run.messages(id)).as("no step while suspended").containsExactly("step 0", "step 1", "step 2");
            assertThat(run.gm().getGoalStatus(id)).isEqualTo(GoalStatus.SUSPENDED);

            assertThat(CompletableFuture.supplyAsync(() -> run.gm().resumeGoal(id)).join()).isTrue();
            Outcome o = run.join(id, 5_000);
            assertThat(o.status()).isEqualTo(GoalStatus.SUCCEEDED);
            List<String> expected = steps(0, 10);
            expected.add("steps done");
            assertThat(o.messages()).as("every step once, in order: resumed where it was").isEqualTo(expected);
        }
    }

    @Test
    void listenersSeeSuspendedThenActiveAgain() {
        try (ScriptRun run = start()) {
            Map<Long, List<GoalStatus>> seen = new ConcurrentHashMap<>();
            run.gm().addGoalListener(g -> seen.computeIfAbsent(g.id(), k -> new CopyOnWriteArrayList<>()).add(g.status()));
            long id = run.submit("gatedSteps(self,6)");
            assertThat(gate.awaitReached("g", 5_000)).isTrue();
            run.gm().suspendGoal(id);
            gate.open("g");
            assertThat(run.awaitStatus(id, GoalStatus.SUSPENDED, 2_000)).isTrue();
            run.gm().resumeGoal(id);
            assertThat(run.join(id, 5_000).status()).isEqualTo(GoalStatus.SUCCEEDED);
            ScriptRun.awaitTerminalEvent(seen.get(id), 2_000);
            assertThat(seen.get(id)).containsSubsequence(GoalStatus.PENDING, GoalStatus.ACTIVE, GoalStatus.SUSPENDED,
                    GoalStatus.ACTIVE, GoalStatus.SUCCEEDED);
            assertThat(seen.get(id)).endsWith(GoalStatus.SUCCEEDED);
            assertThat(seen.get(id).stream().filter(GoalStatus::isTerminated)).hasSize(1);
        }
    }

    @Test
    void listenersAreToldOfEachStatusChangeExactlyOnce() {
        try (ScriptRun run = start()) {
            Map<Long, List<GoalStatus>> seen = new ConcurrentHashMap<>();
            run.gm().addGoalListener(g -> seen.computeIfAbsent(g.id(), k -> new CopyOnWriteArrayList<>()).add(g.status()));
            long id = run.submit("gatedSteps(self,6)");
            assertThat(gate.awaitReached("g", 5_000)).isTrue();
            run.gm().resumeGoal(id); // not suspended: no change, no event
            run.gm().suspendGoal(id);
            gate.open("g");
            assertThat(run.awaitStatus(id, GoalStatus.SUSPENDED, 2_000)).isTrue();
            run.gm().resumeGoal(id);
            assertThat(run.join(id, 5_000).status()).isEqualTo(GoalStatus.SUCCEEDED);
            ScriptRun.awaitTerminalEvent(seen.get(id), 2_000);
            assertThat(seen.get(id)).containsExactly(GoalStatus.PENDING, GoalStatus.ACTIVE, GoalStatus.SUSPENDED,
                    GoalStatus.ACTIVE, GoalStatus.SUCCEEDED);
        }
    }

    @Test
    void suspendPausesTheGoalsAsyncBlocksToo() {
        try (ScriptRun run = start()) {
            long id = run.submit("gatedAsyncSteps()");
            assertThat(gate.awaitReached("a", 5_000)).isTrue();
            assertThat(gate.awaitReached("b", 5_000)).isTrue();
            run.gm().suspendGoal(id);
            gate.open("a");
            gate.open("b");
            assertThat(run.awaitStatus(id, GoalStatus.SUSPENDED, 2_000)).isTrue();
            ScriptRun.sleep(300);
            assertThat(run.messages(id)).as("no async step while suspended")
                    .containsExactlyInAnyOrder("a0", "a1", "a2", "b0", "b1", "b2");
            run.gm().resumeGoal(id);
            Outcome o = run.join(id, 5_000);
            assertThat(o.status()).isEqualTo(GoalStatus.SUCCEEDED);
            List<String> m = o.messages();
            assertThat(m).hasSize(13);
            assertThat(m.stream().filter(x -> x.matches("a[0-9]"))).containsExactly("a0", "a1", "a2", "a3", "a4", "a5");
            assertThat(m.stream().filter(x -> x.matches("b[0-9]"))).containsExactly("b0", "b1", "b2", "b3", "b4", "b5");
            assertThat(m.get(12)).isEqualTo("both done");
        }
    }

    @Test
    void aSuspendedGoalsRunningPrimitiveFinishesFirst() {
        try (ScriptRun run = start()) {
            long id = run.submit("gatedWorkThenLog()");
            assertThat(gate.awaitReached("work", 5_000)).isTrue();
            run.gm().suspendGoal(id);
            ScriptRun.sleep(100);
            assertThat(run.gm().getGoalStatus(id)).as("a running primitive is not cut short")
                    .isEqualTo(GoalStatus.ACTIVE);
            gate.open("work");
            assertThat(run.awaitStatus(id, GoalStatus.SUSPENDED, 3_000)).isTrue();
            ScriptRun.sleep(100);
            assertThat(run.messages()).as("the step after the primitive waits for the resume").isEmpty();
            run.gm().resumeGoal(id);
            Outcome o = run.join(id, 5_000);
            assertThat(o.status()).isEqualTo(GoalStatus.SUCCEEDED);
            assertThat(o.messages()).containsExactly("after work");
        }
    }

    @Test
    void aSuspendedGoalCanBeCancelled() {
        try (ScriptRun run = start()) {
            long id = run.submit("gatedSteps(self,10)");
            assertThat(gate.awaitReached("g", 5_000)).isTrue();
            run.gm().suspendGoal(id);
            gate.open("g");
            assertThat(run.awaitStatus(id, GoalStatus.SUSPENDED, 2_000)).isTrue();
            assertThat(run.gm().cancelGoal(id)).isTrue();
            Outcome o = run.join(id, 2_000);
            assertThat(o.status()).isEqualTo(GoalStatus.CANCELED);
            assertThat(o.messages()).containsExactly("step 0", "step 1", "step 2");
        }
    }

    @Test
    void suspendingAndResumingAPendingGoal() {
        try (ScriptRun run = startBounded()) {
            List<Long> spinners = fillPool(run);
            long id = run.submit("steps(self,3)");
            assertThat(run.gm().getGoalStatus(id)).isEqualTo(GoalStatus.PENDING);
            assertThat(run.gm().suspendGoal(id)).isTrue();
            cancelAll(run, spinners);
            // a worker is free: the goal starts but must not take a step while suspended
            ScriptRun.sleep(300);
            assertThat(run.messages(id)).isEmpty();
            assertThat(run.gm().getGoalStatus(id)).isEqualTo(GoalStatus.SUSPENDED);
            assertThat(run.gm().resumeGoal(id)).isTrue();
            Outcome o = run.join(id, 5_000);
            assertThat(o.status()).isEqualTo(GoalStatus.SUCCEEDED);
            assertThat(o.messages()).containsExactly("step 0", "step 1", "step 2", "steps done");
        }
    }

    @Test
    void aPendingGoalIsSuspendedAsSoonAsSuspendReturns() {
        try (ScriptRun run = startBounded()) {
            List<Long> spinners = fillPool(run);
            long id = run.submit("steps(self,3)");
            assertThat(run.gm().suspendGoal(id)).isTrue();
            GoalStatus s = run.gm().getGoalStatus(id);
            cancelAll(run, spinners);
            run.gm().cancelGoal(id);
            assertThat(s).isEqualTo(GoalStatus.SUSPENDED);
        }
    }

    @Test
    void interruptHooksRunOnSuspendResumeAndCancel() {
        try (ScriptRun run = start()) {
            long id = run.submit("callsGatedHooked()");
            assertThat(gate.awaitReached("g1", 5_000)).isTrue();
            run.gm().suspendGoal(id);
            gate.open("g1");
            assertThat(run.awaitMessage("suspend hook", 2_000)).isTrue();
            assertThat(run.awaitStatus(id, GoalStatus.SUSPENDED, 2_000)).isTrue();
            run.gm().resumeGoal(id);
            assertThat(run.awaitMessage("resume hook", 2_000)).isTrue();
            assertThat(gate.awaitReached("g4", 5_000)).isTrue();
            run.gm().cancelGoal(id);
            Outcome o = run.join(id, 5_000);
            assertThat(o.status()).isEqualTo(GoalStatus.CANCELED);
            assertThat(o.messages()).containsExactly("hooked step 0", "hooked step 1", "suspend hook", "resume hook",
                    "hooked step 2", "hooked step 3", "hooked step 4", "cancel hook");
        }
    }

    @Test
    void aRacingResumeDoesNotRepeatTheTerminalEvent() throws Exception {
        try (ScriptRun run = start()) {
            Map<Long, List<GoalStatus>> seen = new ConcurrentHashMap<>();
            run.gm().addGoalListener(g -> seen.computeIfAbsent(g.id(), k -> new CopyOnWriteArrayList<>()).add(g.status()));
            for (int i = 0; i < 300; i++) {
                long id = run.submit("steps(self,1)");
                Thread resumer = new Thread(() -> {
                    while (run.gm().resumeGoal(id)) {
                        Thread.onSpinWait();
                    }
                });
                resumer.start();
                run.gm().cancelGoal(id);
                resumer.join(5_000);
                run.join(id, 5_000);
                ScriptRun.awaitTerminalEvent(seen.get(id), 2_000);
            }
            for (Map.Entry<Long, List<GoalStatus>> e : seen.entrySet()) {
                assertThat(e.getValue().stream().filter(GoalStatus::isTerminated)).as("goal " + e.getKey()).hasSize(1);
            }
        }
    }

    @Test
    void aCancelWaitsForARunningFinallyBlockToEnd() {
        try (ScriptRun run = start()) {
            List<String> messagesAtCancel = new CopyOnWriteArrayList<>();
            run.gm().addGoalListener(g -> {
                if (g.status() == GoalStatus.CANCELED) {
                    messagesAtCancel.addAll(run.messages(g.id()));
                }
            });
            long id = run.submit("longFinally()");
            assertThat(run.awaitMessage("working", 5_000)).isTrue();
            run.gm().cancelGoal(id);
            assertThat(run.awaitMessage("finally begins", 2_000)).isTrue();
            run.gm().cancelGoal(id); // a second cancel does not cut the finally short
            Outcome o = run.join(id, 5_000);
            assertThat(o.status()).isEqualTo(GoalStatus.CANCELED);
            assertThat(o.messages()).containsExactly("working", "finally begins", "finally ends");
            assertThat(ScriptRun.await(() -> !messagesAtCancel.isEmpty(), 2_000)).isTrue();
            assertThat(messagesAtCancel).containsExactly("working", "finally begins", "finally ends");
        }
    }

    // ------------------------------------------------------------------ terminal statuses

    @Test
    void terminalStatusesNeverChange() {
        try (ScriptRun run = start()) {
            Outcome ok = run.goal("quick()");
            assertThat(ok.status()).isEqualTo(GoalStatus.SUCCEEDED);
            assertThat(run.gm().cancelGoal(ok.id())).isFalse();
            assertThat(run.gm().suspendGoal(ok.id())).isFalse();
            assertThat(run.gm().resumeGoal(ok.id())).isFalse();
            assertThat(run.gm().getGoalStatus(ok.id())).isEqualTo(GoalStatus.SUCCEEDED);
            assertThat(run.gm().getActionStatus(ok.id())).isEqualTo(ActionStatus.SUCCESS);

            Outcome bad = run.goal("noSuchThing(self)");
            assertThat(bad.status()).isEqualTo(GoalStatus.FAILED);
            assertThat(run.gm().cancelGoal(bad.id())).isFalse();
            assertThat(run.gm().getGoalStatus(bad.id())).isEqualTo(GoalStatus.FAILED);

            long c = run.submit("sleepWithFinally()");
            assertThat(run.awaitMessage("sleeping", 5_000)).isTrue();
            assertThat(run.gm().cancelGoal(c)).isTrue();
            assertThat(run.join(c).status()).isEqualTo(GoalStatus.CANCELED);
            assertThat(run.gm().cancelGoal(c)).isFalse();
            assertThat(run.gm().resumeGoal(c)).isFalse();
            assertThat(run.gm().getGoalStatus(c)).isEqualTo(GoalStatus.CANCELED);
        }
    }
}
