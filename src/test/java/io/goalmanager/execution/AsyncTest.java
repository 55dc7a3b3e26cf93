package io.goalmanager.execution;

import io.goalmanager.goal.ActionStatus;
import io.goalmanager.goal.GoalInfo;
import io.goalmanager.goal.GoalStatus;
import io.goalmanager.testsupport.ScriptRun;
import io.goalmanager.testsupport.ScriptRun.Outcome;
import org.junit.jupiter.api.Test;

import static org.assertj.core.api.Assertions.assertThat;

/** async and join (docs/semantics.md#async). */
class AsyncTest {
    private static ScriptRun start() {
        return ScriptRun.with().resource("asl/execution/async.asl").start();
    }

    @Test
    void asyncGivesALongIdAtOnceAndTheBodyRunsLater() {
        try (ScriptRun run = start()) {
            Outcome o = run.succeeded("idAtOnce()");
            assertThat(o.messages()).containsExactly("got id of class java.lang.Long", "async done", "joined");
        }
    }

    @Test
    void theBodyRunsOnASnapshotOfTheVariables() {
        try (ScriptRun run = start()) {
            Outcome o = run.succeeded("snapshot()");
            assertThat(o.messages()).containsExactly("outside set 3", "inside sees 1", "inside set 2",
                    "outside after join 3");
        }
    }

    @Test
    void eachBlockKeepsTheValuesOfItsOwnStart() {
        try (ScriptRun run = start()) {
            Outcome o = run.succeeded("loopSnapshots()");
            assertThat(o.messages()).containsExactlyInAnyOrder("async 0", "async 1", "async 2");
        }
    }

    @Test
    void joinWithATimeoutGivesProgressWhileTheBlockRuns() {
        try (ScriptRun run = start()) {
            Outcome o = run.succeeded("joinTimeout()");
            assertThat(o.messages()).containsExactly("after short join PROGRESS", "slow block done",
                    "after full join SUCCESS", "joined again SUCCESS");
        }
    }

    @Test
    void joinGivesTheBlocksFinalStatusAndAJoinedFailureDoesNotFailTheAction() {
        try (ScriptRun run = start()) {
            Outcome o = run.succeeded("joinStatuses()");
            assertThat(o.messages()).containsExactly("ok block", "ok gives SUCCESS", "exit gives FAIL_NOTFOUND",
                    "failed call gives FAIL", "precondition gives FAIL_PRECONDITIONS");
            Outcome j = run.succeeded("joinedFailure()");
            assertThat(j.messages()).containsExactly("joined FAIL_PRECONDITIONS");
        }
    }

    @Test
    void exitAndReturnInsideAsyncEndOnlyTheBlock() {
        try (ScriptRun run = start()) {
            Outcome o = run.succeeded("exitAndReturnInAsync()");
            assertThat(o.messages()).containsExactlyInAnyOrder("a runs", "b runs", "a gives SUCCESS",
                    "b gives SUCCESS", "outer script goes on");
            assertThat(o.messages()).containsSubsequence("a runs", "a gives SUCCESS", "b gives SUCCESS",
                    "outer script goes on");
            assertThat(o.messages()).containsSubsequence("b runs", "b gives SUCCESS");
            assertThat(o.messages()).endsWith("outer script goes on");
        }
    }

    @Test
    void anActionDoesNotCompleteBeforeItsAsyncBlocks() {
        try (ScriptRun run = start()) {
            Outcome o = run.succeeded("waitsForChildren()");
            assertThat(o.messages()).containsExactly("spawner body done", "child done", "after spawner");
        }
    }

    @Test
    void anUnjoinedFailedBlockFailsItsActionWithFailChild() {
        try (ScriptRun run = start()) {
            Outcome o = run.goal("leaky()");
            assertThat(o.status()).isEqualTo(GoalStatus.FAILED);
            assertThat(o.actionStatus()).isEqualTo(ActionStatus.FAIL_CHILD);
            assertThat(o.messages()).containsExactly("leaky body done");

            Outcome c = run.succeeded("callsLeaky()");
            assertThat(c.messages()).containsExactly("leaky body done", "caught child failure");
        }
    }

    @Test
    void nestedAsyncBlocksAreWaitedFor() {
        try (ScriptRun run = start()) {
            Outcome o = run.succeeded("nestedAsync()");
            assertThat(o.messages()).containsExactlyInAnyOrder("first inner", "second inner", "short join PROGRESS",
                    "slow inner done", "full join SUCCESS");
            assertThat(o.messages()).endsWith("slow inner done", "full join SUCCESS");
        }
    }

    @Test
    void anUnjoinedFailedInnerBlockFailsTheOuterBlock() {
        try (ScriptRun run = start()) {
            Outcome o = run.succeeded("nestedFailure()");
            assertThat(o.messages()).containsExactly("outer block body done", "outer gives FAIL_CHILD");
        }
    }

    @Test
    void blocksRunConcurrently() {
        try (ScriptRun run = start()) {
            Outcome o = run.succeeded("parallel()");
            GoalInfo info = run.info(o.id());
            // four blocks of 500 ms each: concurrently well under their 2,000 ms sum
            assertThat(info.ended() - info.started()).isBetween(450L, 1_500L);
        }
    }

    @Test
    void joiningAnUnknownIdFails() {
        try (ScriptRun run = start()) {
            Outcome o = run.goal("joinUnknown()");
            assertThat(o.status()).isEqualTo(GoalStatus.FAILED);
            assertThat(o.actionStatus()).isEqualTo(ActionStatus.FAIL);
        }
    }
}
