package io.goalmanager.goal;

import io.goalmanager.testsupport.Faulty;
import io.goalmanager.testsupport.LogCapture;
import io.goalmanager.testsupport.ScriptRun;
import io.goalmanager.testsupport.ScriptRun.Outcome;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * A {@link VirtualMachineError} in a goal (a primitive on the primitive threads, a context primitive
 * on the goal's thread, an operator, an async block) fails that goal with {@code error(Class,"message")}
 * and nothing else: scripts cannot catch it, locks are released, later goals run. A real heap
 * exhaustion is provoked in a child JVM ({@code cli.OutOfMemoryTest}).
 */
class VmErrorTest {
    private final Faulty faulty = new Faulty();
    private LogCapture log;

    @BeforeEach
    void captureLog() {
        log = LogCapture.of(BasicGoalManager.class);
    }

    @AfterEach
    void releaseLog() {
        log.close();
    }

    private ScriptRun start() {
        return ScriptRun.with().resource("asl/goal/vmerrors.asl").component(faulty).start();
    }

    private static Outcome failedWithError(ScriptRun run, String goal, String condition) {
        Outcome o = run.failed(goal, ActionStatus.FAIL);
        assertThat(o.failCondition()).as(o.toString()).isEqualTo(condition);
        return o;
    }

    @Test
    void aStackOverflowInAPrimitiveFailsThatGoalOnly() {
        try (ScriptRun run = start()) {
            long sleeper = run.submit("sleepy()");
            assertThat(run.awaitStatus(sleeper, GoalStatus.ACTIVE, 5_000)).isTrue();
            failedWithError(run, "overflowInPrimitive()", "error(\"java.lang.StackOverflowError\",\"\")");
            assertThat(run.gm().getGoalStatus(sleeper)).as("the other goal goes on").isEqualTo(GoalStatus.ACTIVE);
            run.succeeded("fine()");
            assertThat(run.gm().cancelGoal(sleeper)).isTrue();
            assertThat(run.join(sleeper, 5_000).status()).isEqualTo(GoalStatus.CANCELED);
            assertThat(log.messages()).anyMatch(m -> m.contains("java.lang.StackOverflowError"));
        }
    }

    @Test
    void aStackOverflowOnTheGoalsOwnThreadFailsTheGoal() {
        try (ScriptRun run = start()) {
            failedWithError(run, "overflowInline()", "error(\"java.lang.StackOverflowError\",\"\")");
            run.succeeded("fine()");
        }
    }

    @Test
    void outOfMemoryAndInternalErrorsOfPrimitivesAndOperatorsNameTheError() {
        try (ScriptRun run = start()) {
            failedWithError(run, "outOfMemoryInPrimitive()",
                    "error(\"java.lang.OutOfMemoryError\",\"simulated heap exhaustion\")");
            failedWithError(run, "internalErrorInPrimitive()", "error(\"java.lang.InternalError\",\"simulated JVM fault\")");
            failedWithError(run, "outOfMemoryInOperator()",
                    "error(\"java.lang.OutOfMemoryError\",\"simulated in an operator\")");
            Outcome o = failedWithError(run, "nested()",
                    "error(\"java.lang.OutOfMemoryError\",\"simulated heap exhaustion\")");
            assertThat(o.messages()).isEmpty();
            run.succeeded("fine()");
        }
    }

    @Test
    void aScriptCannotCatchAVirtualMachineError() {
        try (ScriptRun run = start()) {
            Outcome o = failedWithError(run, "catchDoesNotTakeIt()",
                    "error(\"java.lang.OutOfMemoryError\",\"simulated heap exhaustion\")");
            assertThat(o.messages()).isEmpty();
        }
    }

    @Test
    void theFailedGoalsLocksAreReleased() {
        try (ScriptRun run = start()) {
            failedWithError(run, "locked()", "error(\"java.lang.OutOfMemoryError\",\"simulated heap exhaustion\")");
            run.succeeded("lockedFine()");
        }
    }

    @Test
    void anErrorInAnAsyncBlockFailsItsGoal() {
        try (ScriptRun run = start()) {
            Outcome o = run.join(run.submit("asyncFails()"), 10_000);
            assertThat(o.status()).as(o.toString()).isEqualTo(GoalStatus.FAILED);
            assertThat(o.actionStatus()).isEqualTo(ActionStatus.FAIL);
            assertThat(o.failCondition()).isEqualTo("error(\"java.lang.OutOfMemoryError\",\"simulated heap exhaustion\")");
            run.succeeded("fine()");
        }
    }

    @Test
    void theGoalThreadsSurviveManyErrors() {
        try (ScriptRun run = start()) {
            for (int i = 0; i < 50; i++) {
                // a stack overflow on a goal thread fills its 32 MiB stack first: a few of those
                long a = run.submit(i % 10 == 0 ? "overflowInline()" : "internalErrorInPrimitive()");
                long b = run.submit("outOfMemoryInPrimitive()");
                assertThat(run.join(a).status()).isEqualTo(GoalStatus.FAILED);
                assertThat(run.join(b).status()).isEqualTo(GoalStatus.FAILED);
            }
            for (int i = 0; i < 20; i++) {
                run.succeeded("fine()");
            }
            assertThat(faulty.fine.get()).isEqualTo(20);
            assertThat(run.gm().getEnvironment().getExecutor().getWorkerCount()).isPositive();
        }
    }
}
