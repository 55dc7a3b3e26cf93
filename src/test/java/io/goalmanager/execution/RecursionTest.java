package io.goalmanager.execution;

import io.goalmanager.fol.Term;
import io.goalmanager.goal.ActionStatus;
import io.goalmanager.goal.GoalStatus;
import io.goalmanager.testsupport.ScriptRun;
import io.goalmanager.testsupport.ScriptRun.Outcome;
import org.junit.jupiter.api.Test;

import static org.assertj.core.api.Assertions.assertThat;

/** Recursive scripts and the depth limit (docs/semantics.md#recursion). */
class RecursionTest {
    private static ScriptRun start(int maxDepth) {
        return ScriptRun.with().resource("asl/execution/recursion.asl").configure(b -> b.maxDepth(maxDepth)).start();
    }

    @Test
    void deepRecursionWorks() {
        try (ScriptRun run = ScriptRun.with().resource("asl/execution/recursion.asl").start()) {
            Outcome o = run.goal("countdown(500)");
            assertThat(o.status()).as(o.toString()).isEqualTo(GoalStatus.SUCCEEDED);
            assertThat(o.messages()).containsExactly("lift off");

            Outcome s = run.goal("sumTo(300)");
            assertThat(s.status()).as(s.toString()).isEqualTo(GoalStatus.SUCCEEDED);
            assertThat(s.messages()).containsExactly("total 45150");

            Outcome m = run.goal("ping(400)");
            assertThat(m.status()).as(m.toString()).isEqualTo(GoalStatus.SUCCEEDED);
            assertThat(m.messages()).containsExactly("ping done");
        }
    }

    @Test
    void recursionBeyondTheLimitFailsWithStackDepthExceeded() {
        try (ScriptRun run = start(20)) {
            Outcome ok = run.goal("countdown(10)");
            assertThat(ok.status()).as(ok.toString()).isEqualTo(GoalStatus.SUCCEEDED);

            Outcome o = run.goal("countdown(50)");
            assertThat(o.status()).isEqualTo(GoalStatus.FAILED);
            assertThat(o.actionStatus()).isEqualTo(ActionStatus.FAIL);
            assertThat(o.failCondition()).isEqualTo("stackDepthExceeded(20)");
            assertThat(o.messages()).isEmpty();
            Term c = run.gm().getGoal(o.id()).getFailCondition();
            assertThat(c.getName()).isEqualTo("stackDepthExceeded");

            // the goal manager keeps working
            Outcome after = run.goal("countdown(5)");
            assertThat(after.status()).as(after.toString()).isEqualTo(GoalStatus.SUCCEEDED);
            assertThat(after.messages()).containsExactly("lift off");
        }
    }

    @Test
    void theDefaultLimitIsAThousandAndNeverCrashesAThread() {
        try (ScriptRun run = ScriptRun.with().resource("asl/execution/recursion.asl").start()) {
            Outcome o = run.goal("countdown(1500)");
            assertThat(o.status()).isEqualTo(GoalStatus.FAILED);
            assertThat(o.actionStatus()).isEqualTo(ActionStatus.FAIL);
            assertThat(o.failCondition()).isEqualTo("stackDepthExceeded(1000)");
            Outcome after = run.goal("countdown(3)");
            assertThat(after.status()).isEqualTo(GoalStatus.SUCCEEDED);
        }
    }

    @Test
    void theDepthFailureCanBeCaught() {
        try (ScriptRun run = start(15)) {
            Outcome o = run.goal("tooDeepCaught(40)");
            assertThat(o.status()).as(o.toString()).isEqualTo(GoalStatus.SUCCEEDED);
            assertThat(o.messages()).containsExactly("caught stackDepthExceeded(15)", "still running");
        }
    }

    @Test
    void mutualRecursionCountsEveryCall() {
        try (ScriptRun run = start(30)) {
            Outcome o = run.goal("ping(100)");
            assertThat(o.status()).isEqualTo(GoalStatus.FAILED);
            assertThat(o.failCondition()).isEqualTo("stackDepthExceeded(30)");
        }
    }
}
