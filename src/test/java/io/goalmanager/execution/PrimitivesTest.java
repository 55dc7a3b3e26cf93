package io.goalmanager.execution;

import io.goalmanager.db.ActionEntry;
import io.goalmanager.fol.Term;
import io.goalmanager.goal.ActionStatus;
import io.goalmanager.goal.GoalStatus;
import io.goalmanager.testing.Arm;
import io.goalmanager.testing.ScriptRun;
import io.goalmanager.testing.ScriptRun.Outcome;
import io.goalmanager.testing.Sensors;
import io.goalmanager.testing.TestRobot;
import org.junit.jupiter.api.Test;

import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;

import static org.assertj.core.api.Assertions.assertThat;

/** Action primitives: annotated component methods, observers, agent-specific components, tsc: (seed 2.2.3, 2.7.1, 2.8). */
class PrimitivesTest {
    private final TestRobot robot = new TestRobot("mug", "plate");
    private final Sensors sensors = new Sensors();

    private ScriptRun start(String... facts) {
        return ScriptRun.with().resource("asl/execution/primitives.asl").component(robot).component(sensors)
                .fact(facts).start();
    }

    private static Outcome succeeded(ScriptRun run, String goal) {
        Outcome o = run.goal(goal);
        assertThat(o.status()).as(o.toString()).isEqualTo(GoalStatus.SUCCEEDED);
        assertThat(o.actionStatus()).as(o.toString()).isEqualTo(ActionStatus.SUCCESS);
        return o;
    }

    private static Outcome failed(ScriptRun run, String goal, ActionStatus status) {
        Outcome o = run.goal(goal);
        assertThat(o.status()).as(o.toString()).isEqualTo(GoalStatus.FAILED);
        assertThat(o.actionStatus()).as(o.toString()).isEqualTo(status);
        return o;
    }

    @Test
    void aPrimitivesConditionsAndEffectsApply() {
        try (ScriptRun run = start()) {
            Outcome o = succeeded(run, "pickTwice()");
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
            Outcome o = failed(run, "pickUp(cup)", ActionStatus.FAIL_PRECONDITIONS);
            assertThat(o.failCondition()).isEqualTo("not(on(table,cup))");
            assertThat(robot.calls).isEmpty();
            assertThat(robot.observations.get()).isPositive();
        }
    }

    @Test
    void anInferableConditionIsOnlyInferredNeverObserved() {
        sensors.colors.put("car", "red");
        try (ScriptRun run = start("color(wall,red)")) {
            succeeded(run, "paintOver(wall)");
            assertThat(sensors.calls).containsExactly("paintOver(wall)");
            assertThat(sensors.colorLooks.get()).isZero();
            // the camera sees a red car, the belief does not know it: inferable fails
            failed(run, "paintOver(car)", ActionStatus.FAIL_PRECONDITIONS);
            assertThat(sensors.colorLooks.get()).isZero();
        }
    }

    @Test
    void aDefaultConditionIsObservedWhenAnObserverExists() {
        sensors.colors.put("car", "red");
        try (ScriptRun run = start()) {
            succeeded(run, "admire(car)");
            assertThat(sensors.colorLooks.get()).isPositive();
            assertThat(sensors.calls).containsExactly("admire(car)");
        }
    }

    @Test
    void theActorIsPassedOnlyWhenTheFirstParameterIsNamedActor() {
        try (ScriptRun run = start()) {
            Outcome o = succeeded(run, "greetings()");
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
            Outcome o = succeeded(run, "colorOf(mug)");
            assertThat(o.messages()).containsExactly("mug is blue");
            Outcome none = failed(run, "colorOf(ghost)", ActionStatus.FAIL_PRECONDITIONS);
            assertThat(none.messages()).isEmpty();
        }
    }

    @Test
    void aThrowingPrimitiveFailsWithItsException() {
        try (ScriptRun run = start()) {
            Outcome o = failed(run, "explode(\"kaboom\")", ActionStatus.FAIL);
            Term c = run.gm().getGoal(o.id()).getFailCondition();
            assertThat(c.getName()).isEqualTo("exception");
            assertThat(c.getArgs().get(0).getName()).isEqualTo("java.lang.IllegalStateException");
            assertThat(c.getArgs().get(1).getName()).isEqualTo("kaboom");
            assertThat(run.holds("exploded(self)")).as("failure effect").isTrue();
            succeeded(run, "quick()");
        }
    }

    @Test
    void aPrimitiveBlockingPastATimeoutFailsTheActionButItsThreadSurvives() {
        try (ScriptRun run = start()) {
            long t0 = System.nanoTime();
            Outcome o = failed(run, "timedStubborn()", ActionStatus.FAIL);
            long ms = (System.nanoTime() - t0) / 1_000_000;
            assertThat(o.failCondition()).isEqualTo("timeout(timedStubborn)");
            assertThat(ms).as("the action does not wait for the primitive").isLessThan(1_200);
            assertThat(robot.workFinished).isFalse();
            // later goals run while the primitive is still busy
            assertThat(succeeded(run, "quick()").messages()).containsExactly("quick");
            assertThat(succeeded(run, "twice(self,3)").status()).isEqualTo(GoalStatus.SUCCEEDED);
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
            succeeded(run, "quick()");
        }
    }

    @Test
    void aMethodOfTheWrongShapeIsNotAnObserver() {
        try (ScriptRun run = start("odd(thing)")) {
            assertThat(run.gm().getActionDatabase().getObservers().canObserve(io.goalmanager.fol.Predicate.parse("odd(x)"))).isFalse();
            succeeded(run, "handleOdd(thing)");
            assertThat(sensors.calls).containsExactly("handleOdd(thing)");
            failed(run, "handleOdd(other)", ActionStatus.FAIL_PRECONDITIONS);
        }
    }

    @Test
    void anObservableEffectOfAPrimitiveWithoutObserverFailsWithPostconditions() {
        try (ScriptRun run = start()) {
            failed(run, "switchOn()", ActionStatus.FAIL_POSTCONDITIONS);
            assertThat(sensors.calls).containsExactly("switchOn");
            assertThat(run.holds("lit(lamp)")).isFalse();
        }
    }

    @Test
    void sideEffectsAreAppliedButAreNoPostconditions() {
        try (ScriptRun run = start()) {
            succeeded(run, "mop(floor)");
            assertThat(run.holds("cleaned(floor)")).isTrue();
            assertThat(run.holds("wet(floor)")).isTrue();
            ActionEntry mop = run.gm().getActionDatabase().getEntries("mop").get(0);
            assertThat(mop.getPostConditions()).extracting(Object::toString).containsExactly("cleaned(?thing)");
            // a side effect does not make the action a candidate for a goal
            failed(run, "wet(hall)", ActionStatus.FAIL_NOTFOUND);
            succeeded(run, "cleaned(hall)");
            assertThat(sensors.calls).containsExactly("mop(floor)", "mop(hall)");
        }
    }

    @Test
    void tscCallsThePrimitiveDirectlyWithoutConditionsOrEffects() {
        try (ScriptRun run = start()) {
            Outcome o = succeeded(run, "viaTsc()");
            assertThat(o.messages()).containsExactly("tsc twice 10");
            assertThat(robot.calls).containsExactly("pickUp(cup)", "twice(5)");
            assertThat(robot.observations.get()).as("no precondition observed").isZero();
            assertThat(run.holds("holding(self,cup)")).as("no success effect").isFalse();
            assertThat(run.holds("touched(cup)")).as("no always effect").isFalse();
            failed(run, "tscMissing()", ActionStatus.FAIL_NOTFOUND);
        }
    }

    @Test
    void agentSpecificComponentsArePreferredOverGenericOnes() {
        List<String> record = new CopyOnWriteArrayList<>();
        Arm generic = new Arm("generic", record);
        Arm robot1 = new Arm("robot1arm", record);
        try (ScriptRun run = ScriptRun.with().resource("asl/execution/primitives.asl").component(generic)
                .component(robot1, "agent:robot1").start()) {
            Outcome o = succeeded(run, "waveAll()");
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
            failed(run, "waveSelf()", ActionStatus.FAIL_NOTFOUND);
            assertThat(record).isEmpty();
            succeeded(run, "wave(robot1)");
            assertThat(record).containsExactly("robot1arm:wave(robot1)");
        }
    }

    @Test
    void registeringAtRunTimeAndUnregisteringAComponent() {
        List<String> record = new CopyOnWriteArrayList<>();
        Arm arm = new Arm("late", record);
        try (ScriptRun run = start()) {
            failed(run, "waveSelf()", ActionStatus.FAIL_NOTFOUND);
            run.gm().registerComponent(arm);
            succeeded(run, "waveSelf()");
            assertThat(record).containsExactly("late:wave(self)");
            run.gm().unregisterComponent(arm);
            failed(run, "waveSelf()", ActionStatus.FAIL_NOTFOUND);
            assertThat(record).containsExactly("late:wave(self)");
            assertThat(run.gm().getActionDatabase().getEntries("wave")).isEmpty();

            // unregistering takes the observers too
            run.gm().unregisterComponent(robot);
            assertThat(run.gm().getActionDatabase().getObservers().canObserve(io.goalmanager.fol.Predicate.parse("on(table,mug)"))).isFalse();
            failed(run, "pickTwice()", ActionStatus.FAIL_NOTFOUND);
        }
    }

    @Test
    void obsCallsInScriptsAskTheObserversAndBindFreeVariables() {
        try (ScriptRun run = start()) {
            Outcome o = succeeded(run, "observeInScript()");
            assertThat(o.messages()).containsExactly("mug seen", "no cup", "first thing seen: mug");
            Outcome n = succeeded(run, "observeUnobservable()");
            assertThat(n.messages()).hasSize(1);
            assertThat(n.messages().get(0)).startsWith("nobody observes flying: not(found(");
        }
    }

    @Test
    void theActionStatusIsVerifyingEffectsWhileAnObserverChecksThem() throws Exception {
        io.goalmanager.testing.SlowEyes eyes = new io.goalmanager.testing.SlowEyes();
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
        io.goalmanager.testing.SlowEyes eyes = new io.goalmanager.testing.SlowEyes();
        try (ScriptRun run = ScriptRun.with().resource("asl/execution/primitives.asl").component(eyes).start()) {
            Outcome o = failed(run, "handleFragile()", ActionStatus.FAIL_PRECONDITIONS);
            assertThat(o.messages()).isEmpty();
            assertThat(succeeded(run, "quick()").messages()).containsExactly("quick");
        }
    }

    @Test
    void aNegatedConditionIsObservedAndInverted() {
        try (ScriptRun run = start("on(table,cup)")) {
            // the eyes see the mug; the belief's cup is not seen: observation wins over the belief
            failed(run, "ensureGone(mug)", ActionStatus.FAIL_PRECONDITIONS);
            assertThat(succeeded(run, "ensureGone(cup)").messages()).containsExactly("cup is not on the table");
            assertThat(robot.observations.get()).isGreaterThanOrEqualTo(2);
        }
    }
}
