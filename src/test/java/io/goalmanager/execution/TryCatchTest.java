package io.goalmanager.execution;

import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.goal.ActionStatus;
import io.goalmanager.goal.GoalStatus;
import io.goalmanager.testsupport.ScriptRun;
import io.goalmanager.testsupport.ScriptRun.Outcome;
import io.goalmanager.testsupport.TestRobot;
import org.junit.jupiter.api.Test;

import static org.assertj.core.api.Assertions.assertThat;

/** try/catch/finally, exit, return, fail conditions and the travel of failure statuses (docs/semantics.md#failure, #exit). */
class TryCatchTest {
    private final TestRobot robot = new TestRobot();

    private ScriptRun start() {
        return ScriptRun.with().resource("asl/execution/trycatch.asl").component(robot).start();
    }

    private static void succeeded(Outcome o) {
        assertThat(o.status()).as(o.toString()).isEqualTo(GoalStatus.SUCCEEDED);
        assertThat(o.actionStatus()).as(o.toString()).isEqualTo(ActionStatus.SUCCESS);
    }

    private static void failed(Outcome o, ActionStatus status) {
        assertThat(o.status()).as(o.toString()).isEqualTo(GoalStatus.FAILED);
        assertThat(o.actionStatus()).as(o.toString()).isEqualTo(status);
    }

    @Test
    void catchWithAStatusTakesExactlyThatStatus() {
        try (ScriptRun run = start()) {
            Outcome o = run.goal("exactStatus()");
            succeeded(o);
            assertThat(o.messages()).containsExactly("caught preconditions", "after try");
        }
    }

    @Test
    void catchFailDoesNotTakeOtherFailures() {
        try (ScriptRun run = start()) {
            Outcome o = run.goal("plainFailIsNotAnyFailure()");
            failed(o, ActionStatus.FAIL_POSTCONDITIONS);
            assertThat(o.messages()).isEmpty();
        }
    }

    @Test
    void emptyCatchAndCatchWithOnlyAVariableTakeAnyFailure() {
        try (ScriptRun run = start()) {
            Outcome a = run.goal("catchAllEmpty()");
            succeeded(a);
            assertThat(a.messages()).containsExactly("caught by catch()");
            Outcome b = run.goal("catchAllVariable()");
            succeeded(b);
            assertThat(b.messages()).containsExactly("caught broken(arm)");
        }
    }

    @Test
    void theFirstMatchingCatchInSourceOrderRuns() {
        try (ScriptRun run = start()) {
            Outcome o = run.goal("firstMatchWins()");
            succeeded(o);
            assertThat(o.messages()).containsExactly("first", "catch-all first");
        }
    }

    @Test
    void withoutAMatchingCatchTheFailureLeavesTheScriptAfterFinally() {
        try (ScriptRun run = start()) {
            Outcome o = run.goal("noMatchingCatch()");
            failed(o, ActionStatus.FAIL_NOTFOUND);
            assertThat(o.failCondition()).isEqualTo("missing(thing)");
            assertThat(o.messages()).containsExactly("finally on the way out");
        }
    }

    @Test
    void failConditionOfAFailedPreconditionIsItsBoundNegation() {
        try (ScriptRun run = start()) {
            Outcome o = run.goal("preconditionCondition()");
            succeeded(o);
            assertThat(o.messages()).containsExactly("pre: not(at(self,kitchen))",
                    "two: and(not(at(self,kitchen)),not(awake(self)),not(lit(lamp)))");
        }
    }

    @Test
    void failConditionOfAMissingActionIsNotFound() {
        try (ScriptRun run = start()) {
            Outcome o = run.goal("missingActionCondition()");
            succeeded(o);
            assertThat(o.messages()).containsExactly("missing: not(found(noSuchThing))");
        }
    }

    @Test
    void failConditionOfAThrowingPrimitiveIsException() {
        try (ScriptRun run = start()) {
            Outcome o = run.goal("exceptionCondition()");
            succeeded(o);
            assertThat(o.messages()).hasSize(1);
            assertThat(o.messages().get(0)).startsWith("exception: exception(")
                    .contains("java.lang.IllegalStateException").contains("boom went off");

            Outcome u = run.goal("uncaughtException()");
            failed(u, ActionStatus.FAIL);
            Term c = run.gm().getGoal(u.id()).getFailCondition();
            assertThat(c.getName()).isEqualTo("exception");
            assertThat(c.getArgs()).extracting(Symbol::getName)
                    .containsExactly("java.lang.IllegalStateException", "boom went off");
        }
    }

    @Test
    void finallyRunsOnSuccessAndOnCaughtFailure() {
        try (ScriptRun run = start()) {
            Outcome a = run.goal("finallyOnSuccess()");
            succeeded(a);
            assertThat(a.messages()).containsExactly("body", "finally", "after");
            Outcome b = run.goal("finallyOnCaughtFailure()");
            succeeded(b);
            assertThat(b.messages()).containsExactly("body", "catch", "finally", "after");
        }
    }

    @Test
    void aFailureInCatchReplacesTheCaughtOne() {
        try (ScriptRun run = start()) {
            Outcome o = run.goal("failureInCatchReplaces()");
            failed(o, ActionStatus.FAIL_POSTCONDITIONS);
            assertThat(o.failCondition()).isEqualTo("from(catchBlock)");
            assertThat(o.messages()).containsExactly("catch", "finally");
        }
    }

    @Test
    void aFailureInFinallyReplacesTheEarlierOutcome() {
        try (ScriptRun run = start()) {
            Outcome a = run.goal("failureInFinallyReplacesFailure()");
            failed(a, ActionStatus.FAIL_OBLIGATIONS);
            assertThat(a.failCondition()).isEqualTo("from(finallyBlock)");

            Outcome b = run.goal("failureInFinallyReplacesSuccess()");
            failed(b, ActionStatus.FAIL_CHILD);
            assertThat(b.failCondition()).isEqualTo("from(finallyBlock)");
            assertThat(b.messages()).containsExactly("body ok");

            Outcome c = run.goal("failureInFinallyAfterCatch()");
            failed(c, ActionStatus.FAIL_NOTFOUND);
            assertThat(c.messages()).containsExactly("catch");
        }
    }

    @Test
    void exitSuccessAndReturnEndTheScriptSuccessfullyAfterFinally() {
        try (ScriptRun run = start()) {
            Outcome a = run.goal("exitSuccessInTry()");
            succeeded(a);
            assertThat(a.messages()).containsExactly("before exit", "finally");
            Outcome b = run.goal("returnInTry()");
            succeeded(b);
            assertThat(b.messages()).containsExactly("finally after return");
        }
    }

    @Test
    void exitWithoutStatusFailsWithFail() {
        try (ScriptRun run = start()) {
            failed(run.goal("bareExit()"), ActionStatus.FAIL);
            failed(run.goal("emptyExit()"), ActionStatus.FAIL);
        }
    }

    @Test
    void exitGivesItsStatusAndConditionToTheGoal() {
        try (ScriptRun run = start()) {
            Outcome o = run.goal("exitWithCondition()");
            failed(o, ActionStatus.FAIL_POSTCONDITIONS);
            assertThat(o.failCondition()).isEqualTo("not(door(open))");
        }
    }

    @Test
    void aFailureTravelsUnchangedThroughNestedCallsToTheNearestMatchingCatch() {
        try (ScriptRun run = start()) {
            Outcome o = run.goal("catchDeep()");
            succeeded(o);
            assertThat(o.messages()).containsExactly("level3", "level2 finally", "caught deep: deep(three)");
        }
    }

    @Test
    void aFailureTravelsUnchangedThroughNestedCallsToTheGoal() {
        try (ScriptRun run = start()) {
            Outcome a = run.goal("level1()");
            failed(a, ActionStatus.FAIL_OBLIGATIONS);
            assertThat(a.failCondition()).isEqualTo("deep(three)");
            assertThat(a.messages()).containsExactly("level3", "level2 finally");

            Outcome b = run.goal("deepPrecondition()");
            failed(b, ActionStatus.FAIL_PRECONDITIONS);
            assertThat(b.failCondition()).isEqualTo("not(at(self,kitchen))");
            assertThat(b.messages()).isEmpty();
        }
    }

    @Test
    void exitEndsOnlyTheScriptItIsIn() {
        try (ScriptRun run = start()) {
            Outcome o = run.goal("exitEndsOnlyTheCurrentScript()");
            succeeded(o);
            assertThat(o.messages()).containsExactly("inner", "outer goes on");
        }
    }

    @Test
    void nestedTryBlocksUnwindInnerFinallyFirst() {
        try (ScriptRun run = start()) {
            Outcome o = run.goal("nestedTry()");
            succeeded(o);
            assertThat(o.messages()).containsExactly("inner finally", "outer catch", "outer finally");
        }
    }

    @Test
    void aFailureRaisedInACatchIsCaughtByAnEnclosingTry() {
        try (ScriptRun run = start()) {
            Outcome o = run.goal("rethrowFromCatch()");
            succeeded(o);
            assertThat(o.messages()).containsExactly("inner caught reason(first)", "outer caught reason(second)");
        }
    }

    @Test
    void catchVariableNeedsNoDeclaration() {
        try (ScriptRun run = start()) {
            Outcome o = run.goal("catchVariableNeedsNoDeclaration()");
            succeeded(o);
            assertThat(o.messages()).containsExactly("why=reason(one)");
        }
    }

    @Test
    void aFailingOperatorStepInsideTryIsCaught() {
        try (ScriptRun run = start()) {
            Outcome o = run.goal("failingStepInsideTry()");
            succeeded(o);
            assertThat(o.messages()).containsExactly("one", "step failed");
        }
    }

    @Test
    void afterACaughtFailureTheScriptGoesOn() {
        try (ScriptRun run = start()) {
            Outcome o = run.goal("catchThenGoOn()");
            succeeded(o);
            assertThat(o.messages()).containsExactly("recovered", "went on");
        }
    }
}
