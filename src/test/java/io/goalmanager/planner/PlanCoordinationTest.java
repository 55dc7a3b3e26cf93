package io.goalmanager.planner;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.execution.ContextRecord;
import io.goalmanager.fol.Symbol;
import io.goalmanager.goal.Goal;
import io.goalmanager.goal.GoalInfo;
import io.goalmanager.goal.GoalPlan;
import io.goalmanager.goal.GoalStatus;
import io.goalmanager.state.StateListener;
import io.goalmanager.testsupport.PlannerWorlds;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;

import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicLong;

import static io.goalmanager.testsupport.PlannerWorlds.BLOCKS;
import static io.goalmanager.testsupport.PlannerWorlds.planNodes;
import static io.goalmanager.testsupport.PlannerWorlds.run;
import static org.assertj.core.api.Assertions.assertThat;

/** Plans of goals running side by side: ordered when they conflict (a state undone, a lock shared), else not. */
class PlanCoordinationTest {
    private final PlannerWorlds worlds = new PlannerWorlds();

    @AfterEach
    void closeAll() {
        worlds.close();
    }

    @Test
    void aPlanThatUndoesAnotherGoalsPlanIsOrderedAfterItAndKeepsItsGoal() throws Exception {
        GoalManagerImpl gm = worlds.blocks(GoalManagerImpl.builder());
        gm.getStateMachine().assertFact("ontable(d)");
        gm.getStateMachine().assertFact("clear(d)");
        AtomicLong first = new AtomicLong(-1);
        AtomicLong second = new AtomicLong(-1);
        CountDownLatch firstStepping = new CountDownLatch(1);
        // hold the first goal inside its first step until the second goal has its plan
        StateListener gate = gate(gm, first, second, firstStepping);
        gm.getStateMachine().addListener(gate);
        // the gate must know the id before the goal can change the state (it may run at once)
        first.set(nextGoalId(gm));
        assertThat(gm.submitGoal("and(on(a,b),on(b,c))")).isEqualTo(first.get());
        assertThat(firstStepping.await(10, TimeUnit.SECONDS)).isTrue();
        // from the state now, d on a would first take c off a: the same arm, and a's top blocked
        second.set(gm.submitGoal("on(d,a)"));
        assertThat(run(gm, first.get())).isEqualTo(GoalStatus.SUCCEEDED);
        assertThat(run(gm, second.get())).isEqualTo(GoalStatus.SUCCEEDED);
        GoalPlan p2 = gm.getGoal(second.get()).getPlans().get(0);
        assertThat(p2.after()).containsExactly(first.get());
        assertThat(p2.reason()).contains("ordered after goal(s) [" + first.get() + "]");
        // planned from the state the first goal leaves (c is off a by then) and ends with d on a
        assertThat(p2.steps()).doesNotContain("unstack(self,c,a)").last().isEqualTo("stack(self,d,a)");
        for (String f : List.of("on(a,b)", "on(b,c)", "on(d,a)")) {
            assertThat(gm.getStateMachine().holds(f)).as(f).isTrue();
        }
        // and its first step started after the first goal's plan had ended
        ContextRecord plan1 = planNodes(gm.getGoal(first.get())).get(0);
        ContextRecord plan2 = planNodes(gm.getGoal(second.get())).get(0);
        assertThat(plan2.getChildren().get(0).getStarted()).isGreaterThanOrEqualTo(plan1.getEnded());
    }

    /** The id the next submitted goal gets (ids increase by one from the last). */
    private static long nextGoalId(GoalManagerImpl gm) {
        return gm.getGoals().stream().mapToLong(io.goalmanager.goal.GoalInfo::id).max().orElse(0) + 1;
    }

    /** Holds goal {@code first}'s first state change until goal {@code second} has a plan. */
    private static StateListener gate(GoalManagerImpl gm, AtomicLong first, AtomicLong second, CountDownLatch holding) {
        AtomicBoolean held = new AtomicBoolean();
        return change -> {
            if (change.getCause().getGoalId() != first.get() || !held.compareAndSet(false, true)) {
                return;
            }
            holding.countDown();
            long deadline = System.currentTimeMillis() + 10_000;
            while (System.currentTimeMillis() < deadline) {
                Goal g2 = second.get() < 0 ? null : gm.getGoal(second.get());
                if (g2 != null && !g2.getPlans().isEmpty()) {
                    return;
                }
                try {
                    Thread.sleep(5);
                } catch (InterruptedException e) {
                    return;
                }
            }
        };
    }

    @Test
    void plansThatNeedTheSameLockAreOrdered() throws Exception {
        GoalManagerImpl gm = worlds.open(GoalManagerImpl.builder().planner(PlannerSettings.defaults()));
        assertThat(gm.loadScriptText(String.join("\n",
                "() = paint(Symbol ?x) { locks : brush; effects : { success : painted(?x); } }",
                "() = varnish(Symbol ?x) {",
                "  locks : brush;",
                "  conditions : { pre : painted(?x); }",
                "  effects : { success : varnished(?x); }",
                "}"), "paint.asl").ok()).isTrue();
        AtomicLong first = new AtomicLong(-1);
        AtomicLong second = new AtomicLong(-1);
        CountDownLatch holding = new CountDownLatch(1);
        gm.getStateMachine().addListener(gate(gm, first, second, holding));
        // the gate must know the id before the goal can change the state (it may run at once)
        first.set(nextGoalId(gm));
        assertThat(gm.submitGoal("varnished(chair)")).isEqualTo(first.get());
        assertThat(holding.await(10, TimeUnit.SECONDS)).isTrue();
        second.set(gm.submitGoal("varnished(table)"));
        assertThat(run(gm, first.get())).isEqualTo(GoalStatus.SUCCEEDED);
        assertThat(run(gm, second.get())).isEqualTo(GoalStatus.SUCCEEDED);
        GoalPlan p2 = gm.getGoal(second.get()).getPlans().get(0);
        assertThat(p2.steps()).containsExactly("paint(self,table)", "varnish(self,table)");
        assertThat(p2.after()).containsExactly(first.get());
        assertThat(p2.reason()).endsWith("needs lock brush too");
        ContextRecord plan1 = planNodes(gm.getGoal(first.get())).get(0);
        ContextRecord plan2 = planNodes(gm.getGoal(second.get())).get(0);
        assertThat(plan2.getChildren().get(0).getStarted()).isGreaterThanOrEqualTo(plan1.getEnded());
    }

    @Test
    void independentPlansRunSideBySide() {
        // two arms, two disjoint towers: no conflict, no waiting
        GoalManagerImpl gm = worlds.open(GoalManagerImpl.builder().dbFile(BLOCKS));
        for (String f : List.of("ontable(a)", "ontable(b)", "clear(a)", "clear(b)", "handempty(left)",
                "ontable(x)", "ontable(y)", "clear(x)", "clear(y)", "handempty(right)")) {
            gm.getStateMachine().assertFact(f);
        }
        long l = gm.submitGoal("goal(left,and(on(a,b)))");
        long r = gm.submitGoal("goal(right,and(on(x,y)))");
        assertThat(run(gm, l)).isEqualTo(GoalStatus.SUCCEEDED);
        assertThat(run(gm, r)).isEqualTo(GoalStatus.SUCCEEDED);
        assertThat(gm.getGoal(l).getPlan()).containsExactly("pickup(left,a)", "stack(left,a,b)");
        assertThat(gm.getGoal(r).getPlan()).containsExactly("pickup(right,x)", "stack(right,x,y)");
        assertThat(gm.getGoal(l).getPlans().get(0).after()).isEmpty();
        assertThat(gm.getGoal(r).getPlans().get(0).after()).isEmpty();
    }
}
