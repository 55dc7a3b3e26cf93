package io.goalmanager.goal;

import io.goalmanager.action.ActionStatus;
import io.goalmanager.state.StateMachine;
import io.goalmanager.testsupport.ScriptRun;
import io.goalmanager.testsupport.ScriptRun.Outcome;
import io.goalmanager.testsupport.TestRobot;
import org.junit.jupiter.api.Test;

import static org.assertj.core.api.Assertions.assertThat;

/** SIMULATE goals (docs/semantics.md#simulation): primitives not invoked, effects assumed, real state untouched. */
class SimulationTest {
    private final TestRobot robot = new TestRobot("mug");

    private ScriptRun start() {
        return ScriptRun.with().resource("asl/goal/simulation.asl").component(robot)
                .fact("at(self,hallway)", "on(table,mug)").start();
    }

    @Test
    void aSimulatedGoalInvokesNoPrimitiveAndLeavesTheRealStateAlone() {
        try (ScriptRun run = start()) {
            Outcome o = run.simulate("tidy()");
            assertThat(o.status()).as(o.toString()).isEqualTo(GoalStatus.SUCCEEDED);
            assertThat(robot.calls).as("no primitive invoked").isEmpty();
            assertThat(robot.observations.get()).as("no primitive observer invoked").isZero();
            assertThat(robot.onTable).containsExactly("mug");

            StateMachine real = run.gm().getStateMachine();
            assertThat(real.holds("holding(self,mug)")).isFalse();
            assertThat(real.holds("touched(mug)")).isFalse();
            assertThat(real.holds("at(self,kitchen)")).isFalse();
            assertThat(real.holds("at(self,hallway)")).isTrue();

            StateMachine sim = run.gm().getGoal(o.id()).getState();
            assertThat(sim).isNotSameAs(real);
            assertThat(sim.holds("holding(self,mug)")).as("primitive effects assumed").isTrue();
            assertThat(sim.holds("touched(mug)")).isTrue();
            assertThat(sim.holds("at(self,kitchen)")).as("script effects applied to the copy").isTrue();
            assertThat(sim.holds("at(self,hallway)")).isFalse();
            assertThat(sim.holds("on(table,mug)")).as("the copy starts from the real facts").isTrue();
            // a primitive that is not invoked gives its type's default value
            assertThat(o.messages()).containsExactly("twice gave 0", "going from hallway to kitchen");
            assertThat(run.info(o.id()).type()).isEqualTo(ExecutionType.SIMULATE);
        }
    }

    @Test
    void theSameGoalForRealChangesTheRealState() {
        try (ScriptRun run = start()) {
            Outcome o = run.goal("tidy()");
            assertThat(o.status()).as(o.toString()).isEqualTo(GoalStatus.SUCCEEDED);
            assertThat(robot.calls).containsExactly("pickUp(mug)", "twice(21)");
            assertThat(o.messages()).containsExactly("twice gave 42", "going from hallway to kitchen");
            assertThat(run.holds("holding(self,mug)")).isTrue();
            assertThat(run.holds("at(self,kitchen)")).isTrue();
            assertThat(run.gm().getGoal(o.id()).getState()).isSameAs(run.gm().getStateMachine());
        }
    }

    @Test
    void aSimulatedStateGoalSelectsAndRunsOnTheCopy() {
        try (ScriptRun run = start()) {
            Outcome o = run.simulate("at(self,garden)");
            assertThat(o.status()).as(o.toString()).isEqualTo(GoalStatus.SUCCEEDED);
            assertThat(run.holds("at(self,garden)")).isFalse();
            assertThat(run.gm().getGoal(o.id()).getState().holds("at(self,garden)")).isTrue();
            // simulations are independent of each other
            Outcome p = run.simulate("at(self,pantry)");
            StateMachine second = run.gm().getGoal(p.id()).getState();
            assertThat(second.holds("at(self,pantry)")).isTrue();
            assertThat(second.holds("at(self,garden)")).isFalse();
        }
    }

    @Test
    void aSimulatedPrimitiveDoesNotTakeItsRealTime() {
        try (ScriptRun run = start()) {
            long t0 = System.nanoTime();
            Outcome o = run.simulate("useWork()");
            assertThat(o.status()).isEqualTo(GoalStatus.SUCCEEDED);
            assertThat((System.nanoTime() - t0) / 1_000_000).isLessThan(2_000);
            assertThat(robot.count("work")).isZero();
            assertThat(o.messages()).containsExactly("work done");
        }
    }

    @Test
    void aSimulatedObservableEffectIsAssumed() {
        try (ScriptRun run = start()) {
            Outcome real = run.goal("flagged()");
            assertThat(real.actionStatus()).isEqualTo(ActionStatus.FAIL_POSTCONDITIONS);
            Outcome sim = run.simulate("flagged()");
            assertThat(sim.status()).as(sim.toString()).isEqualTo(GoalStatus.SUCCEEDED);
            assertThat(run.gm().getGoal(sim.id()).getState().holds("seen(flag)")).isTrue();
            assertThat(run.holds("seen(flag)")).isFalse();
        }
    }

    @Test
    void aGoalASimulationSubmitsActsOnTheSimulationsOwnState() {
        try (ScriptRun run = start()) {
            Outcome o = run.simulate("errand()");
            // the sub-goal found the simulated move to the kitchen, and the errand found its effect
            assertThat(o.status()).as(o.toString()).isEqualTo(GoalStatus.SUCCEEDED);
            StateMachine sim = run.gm().getGoal(o.id()).getState();
            assertThat(sim.holds("fetched(mug)")).isTrue();
            assertThat(sim.holds("at(self,kitchen)")).isTrue();

            GoalInfo sub = run.gm().getGoals().stream().filter(g -> g.id() != o.id()).findFirst().orElseThrow();
            assertThat(sub.type()).as("simulated, as its caller").isEqualTo(ExecutionType.SIMULATE);
            assertThat(sub.status()).isEqualTo(GoalStatus.SUCCEEDED);
            assertThat(run.gm().getGoal(sub.id()).getState()).as("the caller's state, not a copy of the real one").isSameAs(sim);
            assertThat(run.holds("fetched(mug)")).as("the real state never saw either").isFalse();
            assertThat(run.holds("at(self,hallway)")).isTrue();
        }
    }

    @Test
    void aSimulationSteersOnlySimulatedGoals() {
        try (ScriptRun run = start()) {
            long acting = run.gm().submitGoal("useWork()"); // goal 1: a long primitive, for real
            assertThat(acting).isEqualTo(1);
            Outcome o = run.simulate("steer()");
            assertThat(o.status()).as(o.toString()).isEqualTo(GoalStatus.SUCCEEDED);
            assertThat(o.messages()).containsExactly("cancel simulated: true", "cancel acting: false");
            assertThat(run.gm().getGoalStatus(acting)).isIn(GoalStatus.PENDING, GoalStatus.ACTIVE);
            run.gm().cancelGoal(acting);
        }
    }
}
