package io.goalmanager.execution;

import io.goalmanager.db.ActionEntry;
import io.goalmanager.fol.Term;
import io.goalmanager.goal.ActionStatus;
import io.goalmanager.goal.GoalStatus;
import io.goalmanager.testsupport.Arm;
import io.goalmanager.testsupport.ScriptRun;
import io.goalmanager.testsupport.ScriptRun.Outcome;
import io.goalmanager.testsupport.Sensors;
import io.goalmanager.testsupport.TestRobot;
import org.junit.jupiter.api.Test;

import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;

import static org.assertj.core.api.Assertions.assertThat;

/** Action primitives: annotated component methods, observers, agent-specific components, tsc: (docs/semantics.md#resolution, #observers). */
class PrimitivesTest {
    private final TestRobot robot = new TestRobot("mug", "plate");
    private final Sensors sensors = new Sensors();

    private ScriptRun start(String... facts) {
        return Sensors.start(() -> ScriptRun.with().resource("asl/execution/primitives.asl").component(robot)
                .component(sensors).fact(facts).start());
    }

    @Test
    void aPrimitivesConditionsAndEffectsApply() {
        try (ScriptRun run = start()) {
            Outcome o = run.succeeded("pickTwice()");
            assertThat(robot.calls).containsExactly("pickUp(mug)");
            assertThat(o.messages()).containsExactly("second pick: not(on(table,mug))");
            assertThat(run.holds("holding(self,mug)")).isTrue();
            assertThat(run.holds("touched(mug)")).as("always effect").isTrue();
            assertThat(robot.onTable).containsExactly("plate");
        }
    }

    @Test
    void anObservableConditionIsOnlyObservedNeverInferred() {
        // the belief says the cup is on the table, the eyes do not see it: observe-only wins
        try (ScriptRun run = start("on(table,cup)")) {
            Outcome o = run.failed("pickUp(cup)", ActionStatus.FAIL_PRECONDITIONS);
            assertThat(o.failCondition()).isEqualTo("not(on(table,cup))");
            assertThat(robot.calls).isEmpty();
            assertThat(robot.observations.get()).isPositive();
        }
    }

    @Test
    void anInferableConditionIsOnlyInferredNeverObserved() {
        sensors.colors.put("car", "red");
        try (ScriptRun run = start("color(wall,red)")) {
            run.succeeded("paintOver(wall)");
            assertThat(sensors.calls).containsExactly("paintOver(wall)");
            assertThat(sensors.colorLooks.get()).isZero();
            // the camera sees a red car, the belief does not know it: inferable fails
            run.failed("paintOver(car)", ActionStatus.FAIL_PRECONDITIONS);
            assertThat(sensors.colorLooks.get()).isZero();
        }
    }

    @Test
    void aDefaultConditionIsObservedWhenAnObserverExists() {
        sensors.colors.put("car", "red");
        try (ScriptRun run = start()) {
            run.succeeded("admire(car)");
            assertThat(sensors.colorLooks.get()).isPositive();
            assertThat(sensors.calls).containsExactly("admire(car)");
        }
    }

    @Test
    void theActorIsPassedOnlyWhenTheFirstParameterIsNamedActor() {
        try (ScriptRun run = start()) {
            Outcome o = run.succeeded("greetings()");
            assertThat(o.messages()).containsExactly("self greets Ann", "robot1 greets Bob", "twice 8");
            assertThat(robot.calls).containsExactly("greet(self,Ann)", "greet(robot1,Bob)", "twice(4)");
            ActionEntry greet = run.gm().getActionDatabase().getEntries("greet").get(0);
            assertThat(greet.getInputs()).extracting(r -> r.name()).containsExactly("?name");
        }
    }

    @Test
    void anObserverBindsTheConditionsFreeVariables() {
        sensors.colors.put("mug", "blue");
        try (ScriptRun run = start()) {
            Outcome o = run.succeeded("colorOf(mug)");
            assertThat(o.messages()).containsExactly("mug is blue");
            Outcome none = run.failed("colorOf(ghost)", ActionStatus.FAIL_PRECONDITIONS);
            assertThat(none.messages()).isEmpty();
        }
    }

    @Test
    void aThrowingPrimitiveFailsWithItsException() {
        try (ScriptRun run = start()) {
            Outcome o = run.failed("explode(\"kaboom\")", ActionStatus.FAIL);
            Term c = run.gm().getGoal(o.id()).getFailCondition();
            assertThat(c.getName()).isEqualTo("exception");
            assertThat(c.getArgs().get(0).getName()).isEqualTo("java.lang.IllegalStateException");
            assertThat(c.getArgs().get(1).getName()).isEqualTo("kaboom");
            assertThat(run.holds("exploded(self)")).as("failure effect").isTrue();
            run.succeeded("quick()");
        }
    }

    @Test
    void aPrimitiveBlockingPastATimeoutFailsTheActionButItsThreadSurvives() {
        try (ScriptRun run = start()) {
            long t0 = System.nanoTime();
            Outcome o = run.failed("timedStubborn()", ActionStatus.FAIL);
            long ms = (System.nanoTime() - t0) / 1_000_000;
            assertThat(o.failCondition()).isEqualTo("timeout(timedStubborn)");
            assertThat(ms).as("the action does not wait for the primitive").isLessThan(1_200);
            assertThat(robot.workFinished).isFalse();
            // later goals run while the primitive is still busy
            assertThat(run.succeeded("quick()").messages()).containsExactly("quick");
            assertThat(run.succeeded("twice(self,3)").status()).isEqualTo(GoalStatus.SUCCEEDED);
            // the primitive's thread was not killed: it runs to its end
            long deadline = System.currentTimeMillis() + 5_000;
            while (!robot.workFinished && System.currentTimeMillis() < deadline) {
                ScriptRun.sleep(20);
            }
            assertThat(robot.workFinished).isTrue();
        }
    }

    @Test
    void anObserverReturningTheWrongTypeDoesNotMakeTheConditionHold() {
        try (ScriptRun run = start()) {
            Outcome o = run.goal("handleWeird(thing)");
            assertThat(o.status()).as(o.toString()).isEqualTo(GoalStatus.FAILED);
            assertThat(o.actionStatus()).isEqualTo(ActionStatus.FAIL_PRECONDITIONS);
            assertThat(sensors.weirdLooks.get()).isPositive();
            assertThat(sensors.calls).isEmpty();
            run.succeeded("quick()");
        }
    }

    @Test
    void aMethodOfTheWrongShapeIsNotAnObserver() {
        try (ScriptRun run = start("odd(thing)")) {
            assertThat(run.gm().getActionDatabase().getObservers().canObserve(io.goalmanager.fol.Predicate.parse("odd(x)"))).isFalse();
            run.succeeded("handleOdd(thing)");
            assertThat(sensors.calls).containsExactly("handleOdd(thing)");
            run.failed("handleOdd(other)", ActionStatus.FAIL_PRECONDITIONS);
        }
    }

    @Test
    void anObservableEffectOfAPrimitiveWithoutObserverFailsWithPostconditions() {
        try (ScriptRun run = start()) {
            run.failed("switchOn()", ActionStatus.FAIL_POSTCONDITIONS);
            assertThat(sensors.calls).containsExactly("switchOn");
            assertThat(run.holds("lit(lamp)")).isFalse();
        }
    }

    @Test
    void sideEffectsAreAppliedButAreNoPostconditions() {
        try (ScriptRun run = start()) {
            run.succeeded("mop(floor)");
            assertThat(run.holds("cleaned(floor)")).isTrue();
            assertThat(run.holds("wet(floor)")).isTrue();
            ActionEntry mop = run.gm().getActionDatabase().getEntries("mop").get(0);
            assertThat(mop.getPostConditions()).extracting(Object::toString).containsExactly("cleaned(?thing)");
            // a side effect does not make the action a candidate for a goal
            run.failed("wet(hall)", ActionStatus.FAIL_NOTFOUND);
            run.succeeded("cleaned(hall)");
            assertThat(sensors.calls).containsExactly("mop(floor)", "mop(hall)");
        }
    }

    @Test
    void tscCallsThePrimitiveDirectlyWithoutConditionsOrEffects() {
        try (ScriptRun run = start()) {
            Outcome o = run.succeeded("viaTsc()");
            assertThat(o.messages()).containsExactly("tsc twice 10");
            assertThat(robot.calls).containsExactly("pickUp(cup)", "twice(5)");
            assertThat(robot.observations.get()).as("no precondition observed").isZero();
            assertThat(run.holds("holding(self,cup)")).as("no success effect").isFalse();
            assertThat(run.holds("touched(cup)")).as("no always effect").isFalse();
            run.failed("tscMissing()", ActionStatus.FAIL_NOTFOUND);
        }
    }

    @Test
    void agentSpecificComponentsArePreferredOverGenericOnes() {
        List<String> record = new CopyOnWriteArrayList<>();
        Arm generic = new Arm("generic", record);
        Arm robot1 = new Arm("robot1arm", record);
        try (ScriptRun run = ScriptRun.with().resource("asl/execution/primitives.asl").component(generic)
                .component(robot1, "agent:robot1").start()) {
            Outcome o = run.succeeded("waveAll()");
            assertThat(record).containsExactly("generic:wave(self)", "robot1arm:wave(robot1)", "generic:wave(robot2)",
                    "robot1arm:whoAmI", "generic:whoAmI");
            assertThat(o.messages()).containsExactly("robot1 uses robot1arm, self uses generic");
            assertThat(run.holds("waved(self)")).isTrue();
            assertThat(run.holds("waved(robot1)")).isTrue();
            assertThat(run.holds("waved(robot2)")).isTrue();
        }
    }

    @Test
    void anotherAgentsPrimitiveIsNotFound() {
        List<String> record = new CopyOnWriteArrayList<>();
        try (ScriptRun run = ScriptRun.with().resource("asl/execution/primitives.asl")
                .component(new Arm("robot1arm", record), "agent:robot1").start()) {
            run.failed("waveSelf()", ActionStatus.FAIL_NOTFOUND);
            assertThat(record).isEmpty();
            run.succeeded("wave(robot1)");
            assertThat(record).containsExactly("robot1arm:wave(robot1)");
        }
    }

    @Test
    void registeringAtRunTimeAndUnregisteringAComponent() {
        List<String> record = new CopyOnWriteArrayList<>();
        Arm arm = new Arm("late", record);
        try (ScriptRun run = start()) {
            run.failed("waveSelf()", ActionStatus.FAIL_NOTFOUND);
            run.gm().registerComponent(arm);
            run.succeeded("waveSelf()");
            assertThat(record).containsExactly("late:wave(self)");
            run.gm().unregisterComponent(arm);
            run.failed("waveSelf()", ActionStatus.FAIL_NOTFOUND);
            assertThat(record).containsExactly("late:wave(self)");
            assertThat(run.gm().getActionDatabase().getEntries("wave")).isEmpty();

            // unregistering takes the observers too
            run.gm().unregisterComponent(robot);
            assertThat(run.gm().getActionDatabase().getObservers().canObserve(io.goalmanager.fol.Predicate.parse("on(table,mug)"))).isFalse();
            run.failed("pickTwice()", ActionStatus.FAIL_NOTFOUND);
        }
    }

    @Test
    void obsCallsInScriptsAskTheObserversAndBindFreeVariables() {
        try (ScriptRun run = start()) {
            Outcome o = run.succeeded("observeInScript()");
            assertThat(o.messages()).containsExactly("mug seen", "no cup", "first thing seen: mug");
            Outcome n = run.succeeded("observeUnobservable()");
            assertThat(n.messages()).hasSize(1);
            assertThat(n.messages().get(0)).startsWith("nobody observes flying: not(found(");
        }
    }

    @Test
    void theActionStatusIsVerifyingEffectsWhileAnObserverChecksThem() throws Exception {
        io.goalmanager.testsupport.SlowEyes eyes = new io.goalmanager.testsupport.SlowEyes();
        try (ScriptRun run = ScriptRun.with().resource("asl/execution/primitives.asl").component(eyes).start()) {
            long id = run.submit("inspectThing()");
            assertThat(eyes.looking.await(5, java.util.concurrent.TimeUnit.SECONDS)).isTrue();
            assertThat(run.gm().getActionStatus(id)).isEqualTo(ActionStatus.VERIFYING_EFFECTS);
            assertThat(run.gm().getGoalStatus(id)).isEqualTo(GoalStatus.ACTIVE);
            eyes.release.countDown();
            Outcome o = run.join(id);
            assertThat(o.status()).as(o.toString()).isEqualTo(GoalStatus.SUCCEEDED);
            assertThat(o.messages()).containsExactly("body done");
            assertThat(run.holds("inspected(thing)")).isTrue();
        }
    }

    @Test
    void anObserverThatThrowsMakesTheConditionFailWithoutHarm() {
        io.goalmanager.testsupport.SlowEyes eyes = new io.goalmanager.testsupport.SlowEyes();
        try (ScriptRun run = ScriptRun.with().resource("asl/execution/primitives.asl").component(eyes).start()) {
            Outcome o = run.failed("handleFragile()", ActionStatus.FAIL_PRECONDITIONS);
            assertThat(o.messages()).isEmpty();
            assertThat(run.succeeded("quick()").messages()).containsExactly("quick");
        }
    }

    @Test
    void aNegatedConditionIsObservedAndInverted() {
        try (ScriptRun run = start("on(table,cup)")) {
            // the eyes see the mug; the belief's cup is not seen: observation wins over the belief
            run.failed("ensureGone(mug)", ActionStatus.FAIL_PRECONDITIONS);
            assertThat(run.succeeded("ensureGone(cup)").messages()).containsExactly("cup is not on the table");
            assertThat(robot.observations.get()).isGreaterThanOrEqualTo(2);
        }
    }
}
