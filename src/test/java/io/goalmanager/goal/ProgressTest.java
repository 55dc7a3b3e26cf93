package io.goalmanager.goal;

import io.goalmanager.action.ActionStatus;
import io.goalmanager.testsupport.ScriptRun;
import io.goalmanager.testsupport.ScriptRun.Outcome;
import org.junit.jupiter.api.Test;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * Goals that compute without ever blocking ({@code while (true) { }}, a polling loop) must not keep
 * other goals from starting: the goal threads are time-sliced at the scripts' checkpoints
 * (docs/goals.md, "Goals that compute").
 */
class ProgressTest {
    private static final String[] BUSY = {"busy()", "busyCounting()", "busyWithFinally()", "busy()"};

    private static ScriptRun start() {
        return ScriptRun.with().resource("asl/goal/progress.asl").start();
    }

    private static List<Long> submitBusy(ScriptRun run, int n) {
        List<Long> ids = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            ids.add(run.submit(BUSY[i % BUSY.length]));
        }
        return ids;
    }

    private static void cancelAndAwait(ScriptRun run, List<Long> ids) {
        for (long id : ids) {
            assertThat(run.gm().cancelGoal(id)).as("goal %d is cancellable", id).isTrue();
        }
        for (long id : ids) {
            Outcome o = run.join(id, 10_000);
            assertThat(o.status()).as(o.toString()).isEqualTo(GoalStatus.CANCELED);
            assertThat(o.actionStatus()).as(o.toString()).isEqualTo(ActionStatus.CANCEL);
        }
    }

    @Test
    void eightBusyGoalsDoNotKeepAQuickOneFromEndingWithinOneSecond() {
        try (ScriptRun run = start()) {
            List<Long> busy = submitBusy(run, 8);
            long t0 = System.nanoTime();
            long quick = run.submit("quick()");
            // the requirement is 1 s; the expected delay is a few time slices (tens of ms)
            Outcome o = run.join(quick, 1_000);
            long tookMs = (System.nanoTime() - t0) / 1_000_000;
            assertThat(o.status()).as("quick goal after %d ms: %s", tookMs, o).isEqualTo(GoalStatus.SUCCEEDED);
            assertThat(o.messages()).containsExactly("quick ran");
            assertThat(tookMs).isLessThan(1_000);
            for (long id : busy) {
                assertThat(run.awaitStatus(id, GoalStatus.ACTIVE, 5_000)).as("busy goal %d started", id).isTrue();
            }
            // an ACTIVE goal may still wait for its first turn before its try: a cancel then (correctly)
            // runs no finally block, so the cancels wait until both goals with one are inside it
            assertThat(ScriptRun.await(() -> run.messages().stream().filter("busy in try"::equals).count() == 2, 10_000))
                    .as("both busyWithFinally goals inside their try").isTrue();
            cancelAndAwait(run, busy);
            assertThat(run.messages()).as("finally blocks of the cancelled busy goals")
                    .filteredOn("busy finally ran"::equals).hasSize(2);
        }
    }

    /** The example of docs/goals.md, "Goals that compute": pollers that never sleep, and the goal they wait for. */
    @Test
    void theDocsExampleRunsWithEightPollers() throws Exception {
        String doc = Files.readString(Path.of("docs/goals.md"));
        String section = doc.substring(doc.indexOf("## Goals that compute"));
        int start = section.indexOf("```asl\n") + "```asl\n".length();
        String script = section.substring(start, section.indexOf("```", start));
        try (ScriptRun run = ScriptRun.with().script(script).start()) {
            List<Long> pollers = new ArrayList<>();
            for (int i = 0; i < 8; i++) {
                pollers.add(run.submit("awaitOpenDoor()"));
            }
            run.succeeded("openDoor()");
            for (long id : pollers) {
                Outcome o = run.join(id, 10_000);
                assertThat(o.status()).as(o.toString()).isEqualTo(GoalStatus.SUCCEEDED);
                assertThat(o.messages()).containsExactly("the door is open");
            }
        }
    }

    @Test
    void goalsWaitingInsideJavaDoNotKeepOthersFromStartingEither() {
        try (ScriptRun run = start()) {
            List<Long> waiting = new ArrayList<>();
            for (int i = 0; i < 4; i++) {
                waiting.add(run.submit("sleepInJava()"));
            }
            long t0 = System.nanoTime();
            Outcome o = run.join(run.submit("quick()"), 5_000);
            long tookMs = (System.nanoTime() - t0) / 1_000_000;
            assertThat(o.status()).as("quick goal after %d ms: %s", tookMs, o).isEqualTo(GoalStatus.SUCCEEDED);
            // such a wait counts as computing after twenty slices (200 ms); the sleeps last 3 s
            assertThat(tookMs).isLessThan(2_500);
            // an operator's Java call is not interrupted by a cancel: the goals end after their sleep
            cancelAndAwait(run, waiting);
        }
    }

    @Test
    void quickGoalsKeepStartingWhileBusyGoalsRun() {
        try (ScriptRun run = start()) {
            List<Long> busy = submitBusy(run, 8);
            for (int i = 0; i < 20; i++) {
                Outcome o = run.join(run.submit("quick()"), 5_000);
                assertThat(o.status()).as("quick goal %d: %s", i, o).isEqualTo(GoalStatus.SUCCEEDED);
            }
            cancelAndAwait(run, busy);
        }
    }

    @Test
    void everyBusyGoalMakesProgressInTurn() {
        try (ScriptRun run = start()) {
            List<Long> busy = new ArrayList<>();
            for (int i = 0; i < 8; i++) {
                busy.add(run.submit("busyReporting()"));
            }
            // compute-bound goals take turns (round-robin time slices): each one gets on
            assertThat(ScriptRun.await(() -> busy.stream().allMatch(id -> !run.messages(id).isEmpty()), 10_000))
                    .as("every busy goal logged progress").isTrue();
            cancelAndAwait(run, busy);
        }
    }

    @Test
    void loopsOfEveryShapeStopAtACancel() {
        try (ScriptRun run = start()) {
            List<Long> busy = new ArrayList<>();
            for (String g : List.of("busy()", "busyCounting()", "busyReporting()", "busyFor()", "busyForCounting()",
                    "busyForTwoSteps()", "busyDoWhile()")) {
                busy.add(run.submit(g));
            }
            for (long id : busy) {
                assertThat(run.awaitStatus(id, GoalStatus.ACTIVE, 5_000)).as("busy goal %d started", id).isTrue();
            }
            cancelAndAwait(run, busy);
        }
    }

    @Test
    void suspendAndResumeReachABusyGoal() {
        try (ScriptRun run = start()) {
            List<Long> busy = submitBusy(run, 6);
            long id = run.submit("busyReporting()");
            assertThat(ScriptRun.await(() -> !run.messages(id).isEmpty(), 5_000)).isTrue();
            assertThat(run.gm().suspendGoal(id)).isTrue();
            assertThat(run.awaitStatus(id, GoalStatus.SUSPENDED, 5_000)).isTrue();
            int before = run.messages(id).size();
            ScriptRun.sleep(200);
            assertThat(run.messages(id)).as("no steps while suspended").hasSize(before);
            assertThat(run.gm().resumeGoal(id)).isTrue();
            assertThat(ScriptRun.await(() -> run.messages(id).size() > before, 5_000)).isTrue();
            busy.add(id);
            cancelAndAwait(run, busy);
        }
    }

    @Test
    void beyondTheThreadBoundNewGoalsWaitForAThread() {
        try (ScriptRun run = ScriptRun.with().resource("asl/goal/progress.asl")
                .configure(b -> b.goalThreads(3)).start()) {
            List<Long> busy = submitBusy(run, 3);
            for (long id : busy) {
                assertThat(run.awaitStatus(id, GoalStatus.ACTIVE, 5_000)).isTrue();
            }
            long quick = run.submit("quick()");
            ScriptRun.sleep(300);
            assertThat(run.gm().getGoalStatus(quick)).as("no thread is free").isEqualTo(GoalStatus.PENDING);
            assertThat(run.gm().getEnvironment().getExecutor().getWorkerCount()).isLessThanOrEqualTo(3);
            cancelAndAwait(run, busy.subList(0, 1));
            assertThat(run.join(quick, 5_000).status()).isEqualTo(GoalStatus.SUCCEEDED);
            cancelAndAwait(run, busy.subList(1, 3));
        }
    }
}
