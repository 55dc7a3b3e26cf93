package io.goalmanager.execution;

import io.goalmanager.goal.ActionStatus;
import io.goalmanager.goal.GoalStatus;
import io.goalmanager.testsupport.ScriptRun;
import io.goalmanager.testsupport.ScriptRun.Outcome;
import io.goalmanager.testsupport.TestRobot;
import org.junit.jupiter.api.Disabled;
import org.junit.jupiter.api.Test;

import java.util.List;
import java.util.function.Consumer;

import static org.assertj.core.api.Assertions.assertThat;

/** The action life cycle, step by step (docs/semantics.md#lifecycle). */
class ActionLifecycleTest {
    private final TestRobot robot = new TestRobot("mug");

    private ScriptRun start(String... facts) {
        return start(b -> { }, facts);
    }

    private ScriptRun start(Consumer<io.goalmanager.GoalManagerImpl.Builder> config, String... facts) {
        return ScriptRun.with().resource("asl/execution/lifecycle.asl").component(robot).fact(facts)
                .configure(config).start();
    }

    // ------------------------------------------------------------------ 1. forbidden

    @Test
    void aBadActionFailsWithForbiddenAtTheCallAndNothingOfItRuns() {
        try (ScriptRun run = start(b -> b.badAction("walk"))) {
            Outcome o = run.succeeded("callForbidden()");
            assertThat(o.messages()).containsExactly("forbidden forbidden(walk)");
            assertThat(run.holds("walkFailed(self)")).as("no failure effect for a forbidden action").isFalse();
            assertThat(run.holds("walkTried(self)")).as("no always effect for a forbidden action").isFalse();

            Outcome direct = run.failed("walk()", ActionStatus.FAIL_FORBIDDEN);
            assertThat(direct.messages()).isEmpty();
        }
    }

    @Test
    void anActionWhoseEffectsWouldReachABadStateIsForbidden() {
        try (ScriptRun run = start(b -> b.badState("at(self,lava)"))) {
            Outcome o = run.succeeded("visitLavaAndBeach()");
            assertThat(o.messages()).containsExactly("lava forbidden: forbidden(at(self,lava))", "going to beach");
            assertThat(run.holds("at(self,lava)")).isFalse();
            assertThat(run.holds("at(self,beach)")).isTrue();
        }
    }

    // ------------------------------------------------------------------ 2. locks

    @Test
    void aLockKeepsTwoAsyncBlocksFromRunningTheLockedActionTogether() {
        try (ScriptRun run = start()) {
            Outcome o = run.succeeded("twoMovers()");
            List<String> m = o.messages();
            assertThat(m).hasSize(4);
            String first = m.get(0).substring("begin ".length());
            String second = first.equals("left") ? "right" : "left";
            assertThat(m).containsExactly("begin " + first, "end " + first, "begin " + second, "end " + second);
        }
    }

    @Test
    void aLockKeepsTwoGoalsApart() {
        try (ScriptRun run = start()) {
            long a = run.submit("move(\"one\")");
            long b = run.submit("move(\"two\")");
            assertThat(run.join(a).status()).isEqualTo(GoalStatus.SUCCEEDED);
            assertThat(run.join(b).status()).isEqualTo(GoalStatus.SUCCEEDED);
            List<String> m = run.messages();
            assertThat(m).hasSize(4);
            String first = m.get(0).substring("begin ".length());
            String second = first.equals("one") ? "two" : "one";
            assertThat(m).containsExactly("begin " + first, "end " + first, "begin " + second, "end " + second);
        }
    }

    @Test
    void waitersGetTheLockInArrivalOrder() {
        try (ScriptRun run = start()) {
            Outcome o = run.succeeded("fifo()");
            assertThat(o.messages()).containsExactly("got a", "got b", "got c", "got d", "got e");
        }
    }

    @Test
    void aLockIsReentrantThroughNestedCalls() {
        try (ScriptRun run = start()) {
            Outcome o = run.join(run.submit("outerLocked()"), 5_000);
            assertThat(o.status()).as("no deadlock: " + o).isEqualTo(GoalStatus.SUCCEEDED);
            assertThat(o.messages()).containsExactly("outer has the lock", "inner has the lock too", "outer done");
        }
    }

    @Test
    void aLockIsReleasedWhenItsActionFails() {
        try (ScriptRun run = start()) {
            Outcome o = run.join(run.submit("lockReleasedAfterFailure()"), 5_000);
            assertThat(o.status()).as(o.toString()).isEqualTo(GoalStatus.SUCCEEDED);
            assertThat(o.messages()).containsExactly("failed holding the lock", "begin again", "end again");
        }
    }

    // ------------------------------------------------------------------ 3. pre and obligation conditions

    @Test
    void preconditionsAreAConjunctionOfDisjunctions() {
        try (ScriptRun run = start("a(x)", "b(x)")) {
            run.succeeded("cnf()");
        }
        try (ScriptRun run = start("a(x)", "c(x)")) {
            run.succeeded("cnf()");
        }
        try (ScriptRun run = start("a(x)")) {
            Outcome o = run.failed("cnf()", ActionStatus.FAIL_PRECONDITIONS);
            assertThat(o.failCondition()).isEqualTo("not(or(b(x),c(x)))");
            assertThat(o.messages()).isEmpty();
        }
        try (ScriptRun run = start("b(x)", "c(x)")) {
            Outcome o = run.failed("cnf()", ActionStatus.FAIL_PRECONDITIONS);
            assertThat(o.failCondition()).isEqualTo("not(a(x))");
        }
    }

    @Test
    void obligationsAreCheckedLikePreconditionsWithTheirOwnStatus() {
        try (ScriptRun run = start("ready(self)", "allowed(self)")) {
            assertThat(run.succeeded("obliged()").messages()).containsExactly("obliged ran");
        }
        try (ScriptRun run = start("ready(self)")) {
            Outcome o = run.failed("obliged()", ActionStatus.FAIL_OBLIGATIONS);
            assertThat(o.failCondition()).isEqualTo("not(allowed(self))");
            assertThat(o.messages()).isEmpty();
        }
        try (ScriptRun run = start("allowed(self)")) {
            run.failed("obliged()", ActionStatus.FAIL_PRECONDITIONS);
        }
    }

    @Test
    void aPreconditionFailureAppliesFailureEffectsOnly() {
        try (ScriptRun run = start()) {
            Outcome o = run.failed("preFailsWithEffects()", ActionStatus.FAIL_PRECONDITIONS);
            assertThat(o.failCondition()).isEqualTo("not(key(door))");
            assertThat(run.holds("locked(out)")).isTrue();
            assertThat(run.holds("wrong(always)")).isFalse();
            assertThat(run.holds("wrong(success)")).isFalse();
        }
    }

    // ------------------------------------------------------------------ 4. effects

    @Test
    void alwaysEffectsHoldFromTheStartAndStayWhenTheActionFails() {
        try (ScriptRun run = start()) {
            Outcome o = run.failed("attempt()", ActionStatus.FAIL);
            assertThat(o.messages()).containsExactly("always effect held during the body");
            assertThat(run.holds("tried(self)")).isTrue();
            assertThat(run.holds("failedOnce(self)")).isTrue();
            assertThat(run.holds("done(self)")).isFalse();
        }
    }

    @Test
    void successEffectsOnlyOnSuccess() {
        try (ScriptRun run = start()) {
            run.succeeded("succeed()");
            assertThat(run.holds("triedOk(self)")).isTrue();
            assertThat(run.holds("doneOk(self)")).isTrue();
            assertThat(run.holds("wrong(failure)")).isFalse();
        }
    }

    @Test
    void notAndTildeEffectsRetract() {
        try (ScriptRun run = start("holding(self,cup)", "holding(self,plate)", "holding(self,fork)")) {
            run.succeeded("retractBoth()");
            assertThat(run.holds("holding(self,cup)")).isFalse();
            assertThat(run.holds("holding(self,plate)")).isFalse();
            assertThat(run.holds("holding(self,fork)")).isTrue();
        }
    }

    @Test
    void effectsApplyInDeclarationOrder() {
        try (ScriptRun run = start()) {
            run.succeeded("orderMatters()");
            assertThat(run.holds("flag(one)")).isFalse();
            assertThat(run.holds("flag(two)")).isTrue();
        }
    }

    @Test
    void freeVariablesAreBoundByTheConditionsFirstSolution() {
        try (ScriptRun run = start("at(self,a)")) {
            Outcome o = run.succeeded("moveTo(b)");
            assertThat(o.messages()).containsExactly("moved from a to b");
            assertThat(run.holds("at(self,b)")).isTrue();
            assertThat(run.holds("at(self,a)")).isFalse();
        }
        try (ScriptRun run = start("cup(red)", "cup(blue)")) {
            Outcome o = run.succeeded("pickAnyCup()");
            assertThat(o.messages()).containsExactly("picked red");
            assertThat(run.holds("picked(red)")).isTrue();
            assertThat(run.holds("picked(blue)")).isFalse();
        }
    }

    // ------------------------------------------------------------------ 5. overall conditions

    @Test
    void overallConditionsAreCheckedBeforeEveryStep() {
        try (ScriptRun run = start("powered(self)")) {
            Outcome o = run.failed("patrol()", ActionStatus.FAIL_OVERALLCONDITIONS);
            assertThat(o.messages()).containsExactly("step 0", "step 1", "step 2");
            assertThat(o.failCondition()).isEqualTo("not(powered(self))");
        }
        try (ScriptRun run = start()) {
            Outcome o = run.failed("overallFromStart()", ActionStatus.FAIL_OVERALLCONDITIONS);
            assertThat(o.messages()).isEmpty();
        }
    }

    @Test
    void aBeliefChangeInterruptsALongPrimitiveUnderAnOverallCondition() {
        try (ScriptRun run = start("powered(self)")) {
            long id = run.submit("longPrimitiveUnderOverall()");
            assertThat(robot.awaitWorkStarted(5_000)).isTrue();
            long t0 = System.nanoTime();
            run.gm().getStateMachine().retractFact("powered(self)");
            Outcome o = run.join(id, 5_000);
            long ms = (System.nanoTime() - t0) / 1_000_000;
            assertThat(o.status()).as(o.toString()).isEqualTo(GoalStatus.FAILED);
            assertThat(o.actionStatus()).isEqualTo(ActionStatus.FAIL_OVERALLCONDITIONS);
            assertThat(ms).as("failed promptly after the change").isLessThan(1_000);
            assertThat(o.messages()).isEmpty();
            assertThat(robot.workFinished).isFalse();
        }
    }

    @Test
    void aBeliefChangeInterruptsASleepUnderAnOverallCondition() {
        try (ScriptRun run = start("powered(self)")) {
            long id = run.submit("longSleepUnderOverall()");
            assertThat(run.awaitStatus(id, GoalStatus.ACTIVE, 5_000)).isTrue();
            ScriptRun.sleep(100);
            long t0 = System.nanoTime();
            run.gm().getStateMachine().retractFact("powered(self)");
            Outcome o = run.join(id, 5_000);
            long ms = (System.nanoTime() - t0) / 1_000_000;
            assertThat(o.actionStatus()).as(o.toString()).isEqualTo(ActionStatus.FAIL_OVERALLCONDITIONS);
            assertThat(ms).isLessThan(1_000);
        }
    }

    @Test
    void aPrimitivesOwnOverallConditionInterruptsIt() {
        try (ScriptRun run = start("powered(self)")) {
            long id = run.submit("callDrill()");
            assertThat(robot.awaitWorkStarted(5_000)).isTrue();
            long t0 = System.nanoTime();
            run.gm().getStateMachine().retractFact("powered(self)");
            Outcome o = run.join(id, 5_000);
            long ms = (System.nanoTime() - t0) / 1_000_000;
            assertThat(o.actionStatus()).as(o.toString()).isEqualTo(ActionStatus.FAIL_OVERALLCONDITIONS);
            assertThat(ms).isLessThan(1_000);
            assertThat(robot.workFinished).isFalse();
        }
    }

    @Test
    void anUnrelatedBeliefChangeDoesNotStopTheAction() {
        try (ScriptRun run = start("powered(self)")) {
            long id = run.submit("callDrill()");
            assertThat(robot.awaitWorkStarted(5_000)).isTrue();
            run.gm().getStateMachine().assertFact("weather(sunny)");
            assertThat(run.join(id, 300).status()).isEqualTo(GoalStatus.ACTIVE);
            run.gm().cancelGoal(id);
            assertThat(run.join(id, 5_000).status()).isEqualTo(GoalStatus.CANCELED);
        }
    }

    // ------------------------------------------------------------------ 6. timeout

    @Test
    void anActionThatRunsPastItsTimeoutFails() {
        try (ScriptRun run = start()) {
            long t0 = System.nanoTime();
            Outcome o = run.failed("slowSleep()", ActionStatus.FAIL);
            assertThat(o.failCondition()).isEqualTo("timeout(slowSleep)");
            assertThat((System.nanoTime() - t0) / 1_000_000).isLessThan(2_000);
            assertThat(o.messages()).isEmpty();

            Outcome p = run.failed("slowPrimitive()", ActionStatus.FAIL);
            assertThat(p.failCondition()).isEqualTo("timeout(slowPrimitive)");
            assertThat(robot.workFinished).isFalse();

            assertThat(run.succeeded("fastEnough()").messages()).containsExactly("fast enough");
        }
    }

    // ------------------------------------------------------------------ 7. observable effects

    @Test
    void anEffectFlaggedObservableWithoutAnObserverFailsWithPostconditions() {
        try (ScriptRun run = start()) {
            Outcome o = run.failed("flaggedNoObserver()", ActionStatus.FAIL_POSTCONDITIONS);
            assertThat(o.messages()).containsExactly("body ran");
            assertThat(run.holds("seen(flag)")).isFalse();
            assertThat(run.holds("unflagged(effect)")).as("success effects are not applied").isFalse();
        }
    }

    @Test
    void observableEffectsAreVerifiedByAnObserver() {
        try (ScriptRun run = start()) {
            run.succeeded("putBack(cup)");
            assertThat(robot.calls).contains("place(cup)");
            assertThat(run.holds("on(table,cup)")).isTrue();

            Outcome o = run.failed("fakePutBack(plate)", ActionStatus.FAIL_POSTCONDITIONS);
            assertThat(o.failCondition()).isEqualTo("not(on(table,plate))");
            assertThat(run.holds("on(table,plate)")).isFalse();
            assertThat(run.holds("claimed(plate)")).isFalse();

            // an inferred effect is not observed: simply asserted
            int before = robot.observations.get();
            run.succeeded("inferOnlyEffect(fork)");
            assertThat(run.holds("on(table,fork)")).isTrue();
            assertThat(robot.observations.get()).isEqualTo(before);
        }
    }

    @Test
    void anAslObserverScriptVerifiesEffectsAndConditions() {
        try (ScriptRun run = start()) {
            run.succeeded("markGood()");
            assertThat(run.holds("mark(good)")).isTrue();
            Outcome o = run.failed("markBad()", ActionStatus.FAIL_POSTCONDITIONS);
            assertThat(o.failCondition()).isEqualTo("not(mark(bad))");
            assertThat(run.holds("mark(bad)")).isFalse();
            assertThat(run.succeeded("needsObservedMark()").messages()).containsExactly("saw the good mark");
        }
    }

    // ------------------------------------------------------------------ 8. cancel: nonperf effects

    @Test
    void nonperfEffectsAreAppliedOnCancel() {
        try (ScriptRun run = start()) {
            long id = run.submit("cancellable()");
            assertThat(run.awaitMessage("cancellable started", 5_000)).isTrue();
            assertThat(run.gm().cancelGoal(id)).isTrue();
            Outcome o = run.join(id, 5_000);
            assertThat(o.status()).isEqualTo(GoalStatus.CANCELED);
            assertThat(o.actionStatus()).isEqualTo(ActionStatus.CANCEL);
            assertThat(run.holds("notPerformed(self)")).isTrue();
            assertThat(run.holds("wrong(failure)")).isFalse();
            assertThat(run.holds("wrong(success)")).isFalse();
        }
    }

    // ------------------------------------------------------------------ more

    @Test
    void preconditionsAreAnsweredWithPrologRules() {
        try (ScriptRun run = ScriptRun.with().resource("asl/execution/lifecycle.asl")
                .prolog("connected(hallway,kitchen).\nconnected(kitchen,pantry).\n"
                        + "reachable(X) :- connected(hallway,X).\n"
                        + "reachable(X) :- connected(hallway,Y), connected(Y,X).\n").start()) {
            assertThat(run.succeeded("visit(pantry)").messages()).containsExactly("visiting pantry");
            Outcome o = run.failed("visit(moon)", ActionStatus.FAIL_PRECONDITIONS);
            assertThat(o.failCondition()).isEqualTo("not(reachable(moon))");
        }
    }

    @Test
    void negatedPreconditionsHoldByNegationAsFailure() {
        try (ScriptRun run = start("broken(vase)", "hidden(key)")) {
            assertThat(run.succeeded("pickIntact(cup)").messages()).containsExactly("picked cup");
            Outcome vase = run.failed("pickIntact(vase)", ActionStatus.FAIL_PRECONDITIONS);
            assertThat(vase.failCondition()).isEqualTo("broken(vase)");
            run.failed("pickIntact(key)", ActionStatus.FAIL_PRECONDITIONS);
        }
    }

    @Test
    void finallyRunsWhenTheActionTimesOut() {
        try (ScriptRun run = start()) {
            Outcome o = run.failed("slowWithCleanup()", ActionStatus.FAIL);
            assertThat(o.failCondition()).isEqualTo("timeout(slowWithCleanup)");
            assertThat(o.messages()).containsExactly("cleanup after timeout");
        }
    }

    @Test
    void aFailingActionStillWaitsForItsAsyncBlocks() {
        try (ScriptRun run = start()) {
            Outcome o = run.succeeded("waitsForChildOfFailure()");
            assertThat(o.messages()).containsExactly("child finished", "caught");
        }
    }

    @Test
    void aViolatedOverallConditionStopsTheActionsAsyncBlocksToo() {
        try (ScriptRun run = start("powered(self)")) {
            long id = run.submit("overallWithAsync()");
            assertThat(run.awaitMessage("child sleeping", 5_000)).isTrue();
            long t0 = System.nanoTime();
            run.gm().getStateMachine().retractFact("powered(self)");
            Outcome o = run.join(id, 5_000);
            assertThat(o.actionStatus()).as(o.toString()).isEqualTo(ActionStatus.FAIL_OVERALLCONDITIONS);
            assertThat((System.nanoTime() - t0) / 1_000_000).isLessThan(1_000);
            assertThat(o.messages()).containsExactly("child sleeping");
        }
    }

    @Test
    void anObligationFailureAppliesFailureEffects() {
        try (ScriptRun run = start()) {
            run.failed("obligationFails()", ActionStatus.FAIL_OBLIGATIONS);
            assertThat(run.holds("refused(self)")).isTrue();
        }
    }

    @Test
    void aBadStateIsCheckedAgainstTheEffectsAsTheyWillBeBound() {
        try (ScriptRun run = start(b -> b.badState("picked(poison)"), "cup(red)")) {
            Outcome o = run.succeeded("collectRed()");
            assertThat(o.messages()).containsExactly("collected red");
            assertThat(run.holds("picked(red)")).isTrue();
        }
    }

    @Test
    void aBadStateReachedByAnAlwaysEffectIsForbidden() {
        try (ScriptRun run = start(b -> b.badState("poured(acid)"))) {
            run.failed("pourIn(acid)", ActionStatus.FAIL_FORBIDDEN);
            assertThat(run.holds("poured(acid)")).isFalse();
            run.succeeded("pourIn(water)");
        }
    }

    @Test
    void aBadStateReachedByASideEffectIsForbidden() {
        io.goalmanager.testsupport.Sensors sensors = new io.goalmanager.testsupport.Sensors();
        try (ScriptRun run = io.goalmanager.testsupport.Sensors.start(
                () -> ScriptRun.with().component(sensors).configure(b -> b.badState("wet(floor)")).start())) {
            run.failed("mop(floor)", ActionStatus.FAIL_FORBIDDEN);
            assertThat(sensors.calls).isEmpty();
            assertThat(run.holds("wet(floor)")).isFalse();
        }
    }
}
