package io.goalmanager.goal;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.action.ActionStatus;
import io.goalmanager.execution.ContextRecord;
import io.goalmanager.state.StateMachine;
import io.goalmanager.testsupport.ScriptRun;
import io.goalmanager.testsupport.ScriptRun.Outcome;
import org.junit.jupiter.api.Test;

import java.lang.ref.WeakReference;
import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

/**
 * The bound on the simulated states ended SIMULATE goals keep (docs/goals.md, "Simulation"): the
 * last N keep theirs, older ones stay listed but let go of the copy, so that it can be collected.
 */
class SimulatedStateRetentionTest {

    private static ScriptRun start(int keep) {
        return ScriptRun.with().resource("asl/goal/simstates.asl").fact("at(self,hall)")
                .configure(b -> b.simulatedStateRetention(keep)).start();
    }

    @Test
    void theThirdEndedSimulatedGoalReleasesTheFirstsStateAndTheGoalStaysListed() {
        try (ScriptRun run = start(2)) {
            Outcome first = run.simulate("visit(kitchen)");
            Outcome second = run.simulate("visit(garden)");
            assertThat(first.status()).as(first.toString()).isEqualTo(GoalStatus.SUCCEEDED);
            Goal g1 = run.gm().getGoal(first.id());
            assertThat(g1.getState().holds("visited(kitchen)")).isTrue();
            assertThat(g1.isStateReleased()).isFalse();

            Outcome third = run.simulate("visit(pantry)");
            assertThat(third.status()).as(third.toString()).isEqualTo(GoalStatus.SUCCEEDED);

            assertThat(g1.getState()).as("the oldest of three ended simulated goals lets go of its copy").isNull();
            assertThat(g1.isStateReleased()).isTrue();
            assertThat(run.gm().getGoal(second.id()).getState().holds("visited(garden)")).isTrue();
            assertThat(run.gm().getGoal(third.id()).getState().holds("visited(pantry)")).isTrue();
            assertThat(run.gm().getGoal(second.id()).isStateReleased()).isFalse();

            // still listed with everything but the copy
            assertThat(run.gm().getGoal(first.id())).isSameAs(g1);
            assertThat(run.gm().getGoalStatus(first.id())).isEqualTo(GoalStatus.SUCCEEDED);
            assertThat(run.gm().getActionStatus(first.id())).isEqualTo(ActionStatus.SUCCESS);
            GoalInfo info = run.info(first.id());
            assertThat(info.type()).isEqualTo(ExecutionType.SIMULATE);
            assertThat(info.ended()).isPositive();
            List<ContextRecord> calls = g1.getContextTree().getChildren();
            assertThat(calls).extracting(ContextRecord::getText).containsExactly("visit(self,kitchen)");
            assertThat(calls.get(0).getStatus()).isEqualTo(ActionStatus.SUCCESS);
            assertThat(run.holds("visited(kitchen)")).as("the real state never saw it").isFalse();
        }
    }

    @Test
    void aReleasedCopyIsCollected() throws Exception {
        try (ScriptRun run = start(2)) {
            Outcome first = run.simulate("busyVisit(kitchen)");
            assertThat(first.status()).as(first.toString()).isEqualTo(GoalStatus.SUCCEEDED);
            WeakReference<StateMachine> copy = new WeakReference<>(run.gm().getGoal(first.id()).getState());
            assertThat(copy.get().holds("scanned(kitchen)")).as("its async block ran on the copy").isTrue();
            // the real belief goes on changing: the pages it rewrites are what a kept copy pins
            for (String place : List.of("garden", "pantry", "attic")) {
                run.gm().getStateMachine().assertFact("seen(" + place + ")");
                assertThat(run.simulate("visit(" + place + ")").status()).isEqualTo(GoalStatus.SUCCEEDED);
            }
            assertThat(run.gm().getGoal(first.id()).isStateReleased()).isTrue();
            assertThat(collected(copy)).as("the released copy became unreachable").isTrue();
            // the kept ones are not
            WeakReference<StateMachine> kept = new WeakReference<>(run.gm().getGoal(first.id() + 3).getState());
            assertThat(collected(kept)).isFalse();
        }
    }

    /** Whether the referent is collected within a bounded number of collections. */
    private static boolean collected(WeakReference<?> ref) throws InterruptedException {
        for (int i = 0; i < 20 && ref.get() != null; i++) {
            System.gc();
            Thread.sleep(50);
        }
        return ref.get() == null;
    }

    @Test
    void zeroKeepsNoSimulatedStateAfterItsGoalEnds() {
        try (ScriptRun run = start(0)) {
            Outcome o = run.simulate("visit(kitchen)");
            assertThat(o.status()).as(o.toString()).isEqualTo(GoalStatus.SUCCEEDED);
            Goal g = run.gm().getGoal(o.id());
            assertThat(g.getState()).isNull();
            assertThat(g.isStateReleased()).isTrue();
            assertThat(g.getContextTree().getChildren()).hasSize(1);
        }
    }

    @Test
    void actGoalsKeepTheRealStateAndDoNotCountAgainstTheBound() {
        try (ScriptRun run = start(1)) {
            Outcome sim = run.simulate("visit(kitchen)");
            for (String place : List.of("garden", "pantry", "attic")) {
                Outcome act = run.succeeded("visit(" + place + ")");
                Goal g = run.gm().getGoal(act.id());
                assertThat(g.getState()).isSameAs(run.gm().getStateMachine());
                assertThat(g.isStateReleased()).isFalse();
            }
            assertThat(run.gm().getGoal(sim.id()).getState().holds("visited(kitchen)"))
                    .as("ACT goals ending do not push a simulated state out").isTrue();
        }
        try (ScriptRun run = start(0)) {
            Outcome act = run.succeeded("visit(garden)");
            assertThat(run.gm().getGoal(act.id()).getState()).isSameAs(run.gm().getStateMachine());
            assertThat(run.gm().getGoal(act.id()).isStateReleased()).isFalse();
        }
    }

    @Test
    void aRunningSimulatedGoalNeverLosesItsState() {
        try (ScriptRun run = start(0)) {
            long waiting = run.submit("waitForGo()", ExecutionType.SIMULATE);
            assertThat(run.awaitStatus(waiting, GoalStatus.ACTIVE, ScriptRun.DEFAULT_TIMEOUT_MS)).isTrue();
            for (String place : List.of("kitchen", "garden", "pantry")) {
                assertThat(run.simulate("visit(" + place + ")").status()).isEqualTo(GoalStatus.SUCCEEDED);
            }
            Goal g = run.gm().getGoal(waiting);
            StateMachine copy = g.getState();
            assertThat(copy).as("three simulated goals ended while it ran").isNotNull();
            assertThat(g.isStateReleased()).isFalse();

            copy.assertFact("go(now)"); // what the waiting goal waits for, in its own copy
            Outcome o = run.join(waiting);
            assertThat(o.status()).as(o.toString()).isEqualTo(GoalStatus.SUCCEEDED);
            assertThat(copy.holds("went(now)")).as("it went on acting on its copy").isTrue();
            assertThat(g.getState()).as("released once it ended (0 kept)").isNull();
        }
    }

    @Test
    void loweringTheBoundReleasesTheOldestAtOnce() {
        try (ScriptRun run = start(3)) {
            long a = run.simulate("visit(kitchen)").id();
            long b = run.simulate("visit(garden)").id();
            long c = run.simulate("visit(pantry)").id();
            run.gm().getBasicGoalManager().setSimulatedStateRetention(1);
            assertThat(run.gm().getGoal(a).isStateReleased()).isTrue();
            assertThat(run.gm().getGoal(b).isStateReleased()).isTrue();
            assertThat(run.gm().getGoal(c).isStateReleased()).isFalse();
            assertThat(run.gm().getBasicGoalManager().getSimulatedStateRetention()).isEqualTo(1);
        }
    }

    @Test
    void aSimulatedGoalForgottenByTheEndedGoalBoundKeepsNoCopyEither() throws Exception {
        try (ScriptRun run = ScriptRun.with().resource("asl/goal/simstates.asl")
                .configure(b -> b.goalRetention(2).simulatedStateRetention(10)).start()) {
            long first = run.simulate("visit(kitchen)").id();
            WeakReference<StateMachine> copy = new WeakReference<>(run.gm().getGoal(first).getState());
            Goal held = run.gm().getGoal(first); // a client still holding the goal object
            run.simulate("visit(garden)");
            run.simulate("visit(pantry)");
            assertThat(run.gm().getGoalStatus(first)).isEqualTo(GoalStatus.UNKNOWN);
            assertThat(held.isStateReleased()).isTrue();
            assertThat(collected(copy)).isTrue();
            assertThat(run.gm().getGoal(first + 2).isStateReleased()).isFalse();
        }
    }

    @Test
    void aNegativeBoundIsRefusedWithAClearMessage() {
        assertThatThrownBy(() -> GoalManagerImpl.builder().simulatedStateRetention(-1))
                .isInstanceOf(IllegalArgumentException.class)
                .hasMessage("simulatedStateRetention cannot be negative: -1 (0 keeps no simulated state after its goal ends)");
        try (GoalManagerImpl gm = GoalManagerImpl.builder().build()) {
            assertThat(gm.getBasicGoalManager().getSimulatedStateRetention())
                    .isEqualTo(BasicGoalManager.DEFAULT_SIMULATED_STATE_RETENTION).isEqualTo(1_000);
            assertThatThrownBy(() -> gm.getBasicGoalManager().setSimulatedStateRetention(-5))
                    .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("cannot be negative: -5");
        }
    }
}
