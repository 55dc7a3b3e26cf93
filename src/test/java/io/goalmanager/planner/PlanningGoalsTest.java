package io.goalmanager.planner;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.annotations.Action;
import io.goalmanager.annotations.Condition;
import io.goalmanager.annotations.ConditionType;
import io.goalmanager.annotations.Effect;
import io.goalmanager.annotations.EffectType;
import io.goalmanager.execution.ContextRecord;
import io.goalmanager.fol.Symbol;
import io.goalmanager.goal.ActionStatus;
import io.goalmanager.goal.ExecutionType;
import io.goalmanager.goal.Goal;
import io.goalmanager.goal.GoalInfo;
import io.goalmanager.goal.GoalPlan;
import io.goalmanager.goal.GoalStatus;
import io.goalmanager.state.StateChange;
import io.goalmanager.state.StateListener;
import io.goalmanager.testsupport.LogCapture;
import org.apache.logging.log4j.Level;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicLong;
import java.util.stream.Stream;

import static org.assertj.core.api.Assertions.assertThat;

/** Goals reached by planning, end to end: plans found and run, replans, constraints, simulation, conflicts. */
class PlanningGoalsTest {
    static final Path DIR = Path.of("src/test/resources/asl/planner");
    static final Path BLOCKS = DIR.resolve("blocks.asl");
    static final Path HOUSEHOLD = DIR.resolve("household.asl");
    static final Path HOUSE = DIR.resolve("house.pl");

    private final List<GoalManagerImpl> opened = new ArrayList<>();

    @AfterEach
    void closeAll() {
        opened.forEach(GoalManagerImpl::close);
    }

    private GoalManagerImpl open(GoalManagerImpl.Builder b) {
        GoalManagerImpl gm = b.build();
        opened.add(gm);
        return gm;
    }

    private GoalManagerImpl household() {
        return open(GoalManagerImpl.builder().dbFile(HOUSEHOLD).beliefInit(HOUSE));
    }

    /** Blocks a, b on the table, c on a; the arm is free. */
    private GoalManagerImpl blocks(GoalManagerImpl.Builder b) {
        GoalManagerImpl gm = open(b.dbFile(BLOCKS));
        for (String f : List.of("ontable(a)", "ontable(b)", "on(c,a)", "clear(c)", "clear(b)", "handempty(self)")) {
            gm.getStateMachine().assertFact(f);
        }
        return gm;
    }

    private static GoalStatus run(GoalManagerImpl gm, long id) {
        return gm.joinOnGoal(id, 20_000);
    }

    private static List<String> children(ContextRecord r) {
        List<String> out = new ArrayList<>();
        for (ContextRecord c : r.getChildren()) {
            out.add(c.getText() + " " + c.getStatus());
        }
        return out;
    }

    private static List<ContextRecord> planNodes(Goal g) {
        List<ContextRecord> out = new ArrayList<>();
        for (ContextRecord c : g.getContextTree().getChildren()) {
            if (c.getKind() == ContextRecord.Kind.PLAN) {
                out.add(c);
            }
        }
        return out;
    }

    @Test
    void opensTheDoorThenWalksThrough() {
        GoalManagerImpl gm = household();
        long id = gm.submitGoal("at(self,kitchen)");
        assertThat(run(gm, id)).isEqualTo(GoalStatus.SUCCEEDED);
        Goal g = gm.getGoal(id);
        assertThat(g.getPlan()).containsExactly("openDoor(self,d1)", "walk(self,kitchen)");
        GoalInfo info = gm.getGoals().get(0);
        assertThat(info.plan()).containsExactly("openDoor(self,d1)", "walk(self,kitchen)");
        assertThat(info.actionStatus()).isEqualTo(ActionStatus.SUCCESS);
        assertThat(g.getPlans()).hasSize(1);
        GoalPlan p = g.getPlans().get(0);
        assertThat(p.outcome()).isEqualTo("FOUND");
        assertThat(p.number()).isEqualTo(1);
        assertThat(p.reason()).isEqualTo("no permissible action");
        assertThat(p.after()).isEmpty();
        // the plan is a node of the context tree, its steps are its children
        List<ContextRecord> nodes = planNodes(g);
        assertThat(nodes).hasSize(1);
        assertThat(nodes.get(0).getStatus()).isEqualTo(ActionStatus.SUCCESS);
        assertThat(nodes.get(0).getText()).isEqualTo("plan 1 for at(self,kitchen): openDoor(self,d1), walk(self,kitchen)");
        assertThat(children(nodes.get(0))).containsExactly("openDoor(self,d1) SUCCESS", "walk(self,kitchen) SUCCESS");
        assertThat(gm.getStateMachine().holds("at(self,kitchen)")).isTrue();
        assertThat(gm.getStateMachine().holds("at(self,hall)")).isFalse();
        assertThat(gm.getStateMachine().holds("open(d1)")).isTrue();
    }

    @Test
    void aGoalOneActionReachesDoesNotPlan() {
        GoalManagerImpl gm = household();
        gm.getStateMachine().retractFact("closed(d1)");
        gm.getStateMachine().assertFact("open(d1)");
        long id = gm.submitGoal("at(self,kitchen)");
        assertThat(run(gm, id)).isEqualTo(GoalStatus.SUCCEEDED);
        assertThat(gm.getGoal(id).getPlans()).isEmpty();
        assertThat(gm.getGoals().get(0).plan()).isEmpty();
        assertThat(planNodes(gm.getGoal(id))).isEmpty();
    }

    @Test
    void buildsATowerFromAConjunction() {
        GoalManagerImpl gm = blocks(GoalManagerImpl.builder());
        long id = gm.submitGoal("and(on(a,b),on(b,c))");
        assertThat(run(gm, id)).isEqualTo(GoalStatus.SUCCEEDED);
        assertThat(gm.getGoal(id).getPlan()).containsExactly("unstack(self,c,a)", "putdown(self,c)",
                "pickup(self,b)", "stack(self,b,c)", "pickup(self,a)", "stack(self,a,b)");
        for (String f : List.of("on(a,b)", "on(b,c)", "ontable(c)", "clear(a)", "handempty(self)")) {
            assertThat(gm.getStateMachine().holds(f)).as(f).isTrue();
        }
        assertThat(gm.getStateMachine().holds("on(c,a)")).isFalse();
    }

    @Test
    void aConjunctionThatAlreadyHoldsRunsNothing() {
        GoalManagerImpl gm = blocks(GoalManagerImpl.builder());
        long id = gm.submitGoal("and(on(c,a),ontable(b))");
        assertThat(run(gm, id)).isEqualTo(GoalStatus.SUCCEEDED);
        assertThat(gm.getGoal(id).getPlans()).isEmpty();
        assertThat(gm.getGoal(id).getContextTree().getChildren()).isEmpty();
    }

    @Test
    void anUnreachableGoalFailsWithNotPlan() {
        GoalManagerImpl gm = blocks(GoalManagerImpl.builder());
        long single = gm.submitGoal("on(c,c)");
        long both = gm.submitGoal("and(on(a,b),ontable(nothing))");
        assertThat(run(gm, single)).isEqualTo(GoalStatus.FAILED);
        assertThat(run(gm, both)).isEqualTo(GoalStatus.FAILED);
        // the statuses docs/semantics.md#state-goals gives without a planner: candidates not permissible / no candidate
        assertThat(gm.getActionStatus(single)).isEqualTo(ActionStatus.FAIL_PRECONDITIONS);
        assertThat(gm.getGoal(single).getFailCondition()).hasToString("not(plan(on(c,c)))");
        assertThat(gm.getActionStatus(both)).isEqualTo(ActionStatus.FAIL_NOTFOUND);
        assertThat(gm.getGoal(both).getFailCondition()).hasToString("not(plan(and(on(a,b),ontable(nothing))))");
        GoalPlan p = gm.getGoal(single).getPlans().get(0);
        assertThat(p.outcome()).isEqualTo("NO_PLAN");
        assertThat(p.steps()).isEmpty();
        List<ContextRecord> nodes = planNodes(gm.getGoal(single));
        assertThat(nodes).extracting(ContextRecord::getStatus).containsExactly(ActionStatus.FAIL_PRECONDITIONS);
        // nothing ran: the blocks are where they were
        assertThat(gm.getStateMachine().holds("on(c,a)")).isTrue();
    }

    @Test
    void withoutAPlannerTheStatusAndConditionAreSpecs() {
        GoalManagerImpl gm = open(GoalManagerImpl.builder().dbFile(HOUSEHOLD).beliefInit(HOUSE)
                .planner(PlannerSettings.none()));
        long id = gm.submitGoal("at(self,kitchen)");
        long and = gm.submitGoal("and(at(self,kitchen),open(d1))");
        assertThat(run(gm, id)).isEqualTo(GoalStatus.FAILED);
        assertThat(run(gm, and)).isEqualTo(GoalStatus.FAILED);
        assertThat(gm.getActionStatus(id)).isEqualTo(ActionStatus.FAIL_PRECONDITIONS);
        assertThat(gm.getGoal(id).getFailCondition()).hasToString("not(permissible(actionFor(at(self,kitchen))))");
        assertThat(gm.getActionStatus(and)).isEqualTo(ActionStatus.FAIL_NOTFOUND);
        assertThat(gm.getGoal(id).getPlans()).isEmpty();
        assertThat(gm.getPlannerSettings().kind()).isEqualTo(PlannerSettings.Kind.NONE);
    }

    @Test
    void aScriptsGoalStepPlansInsideTheRunningGoal() {
        GoalManagerImpl gm = household();
        long id = gm.submitGoal("fetchMug(self)");
        assertThat(run(gm, id)).isEqualTo(GoalStatus.SUCCEEDED);
        assertThat(gm.getGoal(id).getPlan()).containsExactly("openDoor(self,d1)", "walk(self,kitchen)",
                "pickUp(self,mug)");
        assertThat(gm.getStateMachine().holds("holding(self,mug)")).isTrue();
        // the plan node hangs under the script's action node
        ContextRecord script = gm.getGoal(id).getContextTree().getChildren().get(0);
        assertThat(script.getChildren()).extracting(ContextRecord::getKind).containsExactly(ContextRecord.Kind.PLAN);
    }

    /** A door that sticks the first time it is pushed. */
    public static final class StickyDoor {
        final AtomicInteger pushes = new AtomicInteger();

        @Action
        @Condition(condition = {"at(?actor,?from)"}, type = ConditionType.PRE)
        @Condition(condition = {"connects(?door,?from,?to)"}, type = ConditionType.PRE)
        @Condition(condition = {"closed(?door)"}, type = ConditionType.PRE)
        @Effect(effects = {"open(?door)", "not(closed(?door))"}, type = EffectType.SUCCESS)
        public void push(Symbol door, Symbol from, Symbol to) {
            if (pushes.incrementAndGet() == 1) {
                throw new IllegalStateException("the door sticks");
            }
        }
    }

    @Test
    void aFailingStepMakesItPlanAgainAndBadActionsAreNeverPlanned() {
        StickyDoor door = new StickyDoor();
        GoalManagerImpl gm = open(GoalManagerImpl.builder().dbFile(HOUSEHOLD).beliefInit(HOUSE)
                .component(door).badAction("openDoor"));
        long id = gm.submitGoal("at(self,kitchen)");
        assertThat(run(gm, id)).isEqualTo(GoalStatus.SUCCEEDED);
        assertThat(door.pushes.get()).isEqualTo(2);
        List<GoalPlan> plans = gm.getGoal(id).getPlans();
        assertThat(plans).hasSize(2);
        assertThat(plans.get(0).steps()).containsExactly("push(self,d1,hall,kitchen)", "walk(self,kitchen)");
        assertThat(plans.get(1).number()).isEqualTo(2);
        assertThat(plans.get(1).reason()).startsWith("step 1 push(self,d1,hall,kitchen) failed: FAIL exception(");
        assertThat(plans.get(1).steps()).containsExactly("push(self,d1,hall,kitchen)", "walk(self,kitchen)");
        List<ContextRecord> nodes = planNodes(gm.getGoal(id));
        assertThat(nodes).extracting(ContextRecord::getStatus).containsExactly(ActionStatus.FAIL, ActionStatus.SUCCESS);
        assertThat(children(nodes.get(0))).containsExactly("push(self,d1,hall,kitchen) FAIL");
        for (GoalPlan p : plans) {
            assertThat(p.steps()).noneMatch(s -> s.startsWith("openDoor"));
        }
    }

    @Test
    void givesUpAfterTheLastReplanWithTheStepsFailure() {
        GoalManagerImpl gm = open(GoalManagerImpl.builder().dbFile(HOUSEHOLD).beliefInit(HOUSE)
                .component(new AlwaysStuck()).badAction("openDoor").planner(PlannerSettings.defaults().withMaxReplans(2)));
        long id = gm.submitGoal("at(self,kitchen)");
        assertThat(run(gm, id)).isEqualTo(GoalStatus.FAILED);
        assertThat(gm.getActionStatus(id)).isEqualTo(ActionStatus.FAIL);
        assertThat(gm.getGoal(id).getFailCondition().toString()).isEqualTo("exception(\"java.lang.IllegalStateException\",\"stuck for good\")");
        assertThat(gm.getGoal(id).getPlans()).hasSize(3); // the plan and two replans
    }

    /** A door that never opens. */
    public static final class AlwaysStuck {
        @Action
        @Condition(condition = {"closed(?door)"}, type = ConditionType.PRE)
        @Effect(effects = {"open(?door)", "not(closed(?door))"}, type = EffectType.SUCCESS)
        public void push(Symbol door) {
            throw new IllegalStateException("stuck for good");
        }
    }

    @Test
    void anUnexpectedChangeOfTheStateMakesItPlanAgain() {
        GoalManagerImpl gm = household();
        AtomicBoolean blown = new AtomicBoolean();
        // the wind shuts d1 once, right after the robot opened it (its last effect)
        gm.getStateMachine().addListener(change -> {
            if (change.getKind() == StateChange.Kind.RETRACT && change.getFact().toString().equals("closed(d1)")
                    && change.getCause().getGoalId() > 0 && blown.compareAndSet(false, true)) {
                gm.getStateMachine().retractFact("open(d1)");
                gm.getStateMachine().assertFact("closed(d1)");
            }
        });
        long id = gm.submitGoal("at(self,kitchen)");
        assertThat(run(gm, id)).isEqualTo(GoalStatus.SUCCEEDED);
        List<GoalPlan> plans = gm.getGoal(id).getPlans();
        assertThat(plans).hasSize(2);
        assertThat(plans.get(1).reason())
                .isEqualTo("the state changed before step 2: step 2 walk(self,kitchen) can no longer run");
        assertThat(planNodes(gm.getGoal(id))).extracting(ContextRecord::getStatus)
                .containsExactly(ActionStatus.FAIL_PRECONDITIONS, ActionStatus.SUCCESS);
        assertThat(gm.getStateMachine().holds("at(self,kitchen)")).isTrue();
    }

    @Test
    void badStatesAreNeverPlannedThrough() {
        // the book is in the bedroom and the robot may not enter it
        GoalManagerImpl gm = open(GoalManagerImpl.builder().dbFile(HOUSEHOLD).beliefInit(HOUSE)
                .badState("at(self,bedroom)"));
        long book = gm.submitGoal("holding(self,book)");
        long mug = gm.submitGoal("holding(self,mug)");
        assertThat(run(gm, book)).isEqualTo(GoalStatus.FAILED);
        assertThat(gm.getActionStatus(book)).isEqualTo(ActionStatus.FAIL_PRECONDITIONS);
        assertThat(gm.getGoal(book).getFailCondition()).hasToString("not(plan(holding(self,book)))");
        assertThat(run(gm, mug)).isEqualTo(GoalStatus.SUCCEEDED);
        assertThat(gm.getStateMachine().holds("at(self,bedroom)")).isFalse();
    }

    @Test
    void aConjunctionWithABadStateIsForbidden() {
        GoalManagerImpl gm = open(GoalManagerImpl.builder().dbFile(HOUSEHOLD).beliefInit(HOUSE)
                .badState("at(?who,bedroom)"));
        long id = gm.submitGoal("and(open(d1),at(self,bedroom))");
        assertThat(run(gm, id)).isEqualTo(GoalStatus.FAILED);
        assertThat(gm.getActionStatus(id)).isEqualTo(ActionStatus.FAIL_FORBIDDEN);
        assertThat(gm.getGoal(id).getFailCondition()).hasToString("forbidden(at(?who,bedroom))");
    }

    @Test
    void aSimulatedGoalPlansOnACopyOfTheState() {
        GoalManagerImpl gm = household();
        long id = gm.submitGoal("holding(self,mug)", ExecutionType.SIMULATE);
        assertThat(run(gm, id)).isEqualTo(GoalStatus.SUCCEEDED);
        Goal g = gm.getGoal(id);
        assertThat(g.getPlan()).containsExactly("openDoor(self,d1)", "walk(self,kitchen)", "pickUp(self,mug)");
        assertThat(g.getState().holds("holding(self,mug)")).isTrue();
        assertThat(g.getState().holds("at(self,kitchen)")).isTrue();
        // the real state is untouched
        assertThat(gm.getStateMachine().holds("at(self,hall)")).isTrue();
        assertThat(gm.getStateMachine().holds("closed(d1)")).isTrue();
        assertThat(gm.getStateMachine().holds("in(mug,kitchen)")).isTrue();
        assertThat(gm.getStateMachine().holds("holding(self,mug)")).isFalse();
    }

    @Test
    void aPlanThatUndoesAnotherGoalsPlanIsOrderedAfterItAndKeepsItsGoal() throws Exception {
        GoalManagerImpl gm = blocks(GoalManagerImpl.builder());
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
        GoalManagerImpl gm = open(GoalManagerImpl.builder().planner(PlannerSettings.defaults()));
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
        GoalManagerImpl gm = open(GoalManagerImpl.builder().dbFile(BLOCKS));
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

    @Test
    void thePddlIsWrittenOutAndThePlanTraced(@TempDir Path out) throws Exception {
        try (LogCapture log = LogCapture.of("io.goalmanager.trace", Level.DEBUG)) {
            GoalManagerImpl gm = open(GoalManagerImpl.builder().dbFile(HOUSEHOLD).beliefInit(HOUSE)
                    .planner(PlannerSettings.defaults().withOutDir(out)));
            long id = gm.submitGoal("at(self,kitchen)");
            assertThat(run(gm, id)).isEqualTo(GoalStatus.SUCCEEDED);
            assertThat(log.messages()).anyMatch(l -> l.startsWith("DEBUG goal " + id + " plan 1 for at(self,kitchen) (no permissible action): FOUND in ")
                    && l.endsWith(" ms: openDoor(self,d1), walk(self,kitchen)"));
            try (Stream<Path> files = Files.list(out)) {
                assertThat(files.map(p -> p.getFileName().toString()).sorted())
                        .containsExactly("goal-" + id + "-plan-1-domain.pddl", "goal-" + id + "-plan-1-problem.pddl");
            }
            String domain = Files.readString(out.resolve("goal-" + id + "-plan-1-domain.pddl"));
            assertThat(domain).contains("(:action walk").contains("(:action opendoor");
            String problem = Files.readString(out.resolve("goal-" + id + "-plan-1-problem.pddl"));
            assertThat(problem).contains("(closed d1)").contains("(:goal (and (gm_at self kitchen)))");
        }
    }

    @Test
    void aGoalCancelledWhilePlanningEndsCancelled() throws Exception {
        // no plan puts b1 on b2 and b2 on b1, but each alone is reachable: the search runs to its bound
        GoalManagerImpl gm = open(GoalManagerImpl.builder().dbFile(BLOCKS)
                .planner(PlannerSettings.defaults().withTimeoutMillis(3_000)));
        for (var f : Pddl4jPlannerTest.towers(10)) {
            gm.getStateMachine().getBelief().assertFact(f);
        }
        long id = gm.submitGoal("and(on(b1,b2),on(b2,b1))");
        long deadline = System.currentTimeMillis() + 5_000;
        while (gm.getGoalStatus(id) == GoalStatus.PENDING && System.currentTimeMillis() < deadline) {
            Thread.sleep(5);
        }
        Thread.sleep(300);
        assertThat(gm.cancelGoal(id)).as("still planning").isTrue();
        assertThat(gm.joinOnGoal(id, 10_000)).isEqualTo(GoalStatus.CANCELED);
        assertThat(gm.getActionStatus(id)).isEqualTo(ActionStatus.CANCEL);
    }

    @Test
    void aSearchThatRunsOutOfTimeFailsWithTimeoutPlan() {
        GoalManagerImpl gm = open(GoalManagerImpl.builder().dbFile(BLOCKS)
                .planner(PlannerSettings.defaults().withTimeoutMillis(300)));
        for (var f : Pddl4jPlannerTest.towers(10)) {
            gm.getStateMachine().getBelief().assertFact(f);
        }
        long id = gm.submitGoal("and(on(b1,b2),on(b2,b1))");
        assertThat(run(gm, id)).isEqualTo(GoalStatus.FAILED);
        assertThat(gm.getActionStatus(id)).isEqualTo(ActionStatus.FAIL_NOTFOUND);
        assertThat(gm.getGoal(id).getFailCondition()).hasToString("timeout(plan(and(on(b1,b2),on(b2,b1))))");
        assertThat(gm.getGoal(id).getPlans()).extracting(GoalPlan::outcome).containsExactly("TIMEOUT");
    }

    @Test
    void goalInfoKeepsItsOldConstructor() {
        GoalInfo old = new GoalInfo(1, "p", "self", ExecutionType.ACT, GoalStatus.PENDING, ActionStatus.INITIALIZED,
                null, 1, 0, 0);
        assertThat(old.plan()).isEmpty();
        GoalInfo nulls = new GoalInfo(1, "p", "self", ExecutionType.ACT, GoalStatus.PENDING, ActionStatus.INITIALIZED,
                null, 1, 0, 0, null);
        assertThat(nulls.plan()).isEmpty();
    }

    @Test
    void theCommandLineSetsThePlanner() {
        GoalManagerImpl gm = GoalManagerImpl.fromArgs("-planner", "none", "-dbfile", HOUSEHOLD.toString());
        opened.add(gm);
        assertThat(gm.getPlannerSettings().kind()).isEqualTo(PlannerSettings.Kind.NONE);
        GoalManagerImpl gm2 = GoalManagerImpl.fromArgs("-plantimeout", "500", "-maxreplans", "1", "-planout", "/tmp/x",
                "-dbfile", HOUSEHOLD.toString());
        opened.add(gm2);
        assertThat(gm2.getPlannerSettings()).isEqualTo(new PlannerSettings(PlannerSettings.Kind.PDDL4J, 500, 1,
                Path.of("/tmp/x"), PlannerSettings.DEFAULT_CONFLICT_WAIT_MILLIS));
        GoalManagerImpl gm3 = GoalManagerImpl.fromArgs("-dbfile", HOUSEHOLD.toString());
        opened.add(gm3);
        assertThat(gm3.getPlannerSettings()).isEqualTo(PlannerSettings.defaults());
    }
}
