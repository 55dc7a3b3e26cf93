package io.goalmanager.goal;

import io.goalmanager.db.ActionDatabase;
import io.goalmanager.execution.ContextRecord;
import io.goalmanager.selector.ActionSelector;
import io.goalmanager.testsupport.Gate;
import io.goalmanager.testsupport.LogCapture;
import io.goalmanager.testsupport.ScriptRun;
import io.goalmanager.testsupport.ScriptRun.Outcome;
import org.junit.jupiter.api.Disabled;
import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.Consumer;

import static org.assertj.core.api.Assertions.assertThat;

/** Goals (docs/semantics.md#goal-forms, #state-goals): signatures and states, selection, failures, goal info, listeners, context tree. */
class GoalSubmissionTest {
    private static ScriptRun start(String... facts) {
        return start(b -> { }, facts);
    }

    private static ScriptRun start(Consumer<io.goalmanager.GoalManagerImpl.Builder> config, String... facts) {
        return ScriptRun.with().resource("asl/goal/goals.asl").fact(facts).configure(config).start();
    }

    // ------------------------------------------------------------------ signature goals

    @Test
    void actionSignatureGoalsWithAndWithoutTheActor() {
        try (ScriptRun run = start()) {
            assertThat(run.succeeded("walkForward(self)").messages()).containsExactly("self walks forward");
            assertThat(run.succeeded("walkForward()").messages()).containsExactly("self walks forward");
            assertThat(run.succeeded("say(self, \"good morning\")").messages()).containsExactly("self says good morning");
            assertThat(run.succeeded("say(\"hi\")").messages()).containsExactly("self says hi");
            Outcome r = run.succeeded("walkForward(robot1)");
            assertThat(r.messages()).containsExactly("robot1 walks forward");
            assertThat(run.info(r.id()).actor()).isEqualTo("robot1");
        }
    }

    @Test
    void theAgentNameIsTheDefaultActor() {
        try (ScriptRun run = start(b -> b.agentName("leader"))) {
            Outcome o = run.succeeded("walkForward()");
            assertThat(o.messages()).containsExactly("leader walks forward");
            assertThat(run.info(o.id()).actor()).isEqualTo("leader");
        }
    }

    // ------------------------------------------------------------------ state goals

    @Test
    void aStateGoalRunsTheCandidateWithTheHighestUtility() {
        try (ScriptRun run = start("at(self,hallway)")) {
            Outcome o = run.succeeded("at(self,kitchen)");
            assertThat(o.messages()).containsExactly("walk self to kitchen");
            assertThat(run.holds("at(self,kitchen)")).isTrue();
            // walk is no longer permissible (not in the hallway): crawl is the only one left
            Outcome p = run.succeeded("at(self,garden)");
            assertThat(p.messages()).containsExactly("crawl self to garden");
        }
    }

    @Test
    void onATieTheActionLoadedFirstWins() {
        try (ScriptRun run = start()) {
            assertThat(run.succeeded("painted(door)").messages()).containsExactly("blue door");
        }
        String reversed = "() = paintGreen(Symbol ?thing) { benefit = 3.0; cost = 2.0; effects : { success : painted(?thing); }"
                + " op:log(\"info\", \"green ?thing\"); }\n"
                + "() = paintBlue(Symbol ?thing) { benefit = 2.0; cost = 1.0; effects : { success : painted(?thing); }"
                + " op:log(\"info\", \"blue ?thing\"); }\n";
        try (ScriptRun run = ScriptRun.of(reversed)) {
            assertThat(run.succeeded("painted(door)").messages()).containsExactly("green door");
        }
    }

    @Test
    void anAlwaysEffectMakesACandidateToo() {
        try (ScriptRun run = start()) {
            assertThat(run.succeeded("rang(bell)").messages()).containsExactly("ringing");
        }
    }

    @Test
    void goalAndObsForms() {
        try (ScriptRun run = start("at(self,hallway)")) {
            Outcome g = run.succeeded("goal(self,at(self,kitchen))");
            assertThat(g.messages()).containsExactly("walk self to kitchen");
            Outcome r = run.succeeded("goal(robot1,at(robot1,pantry))");
            assertThat(r.messages()).containsExactly("crawl robot1 to pantry");
            assertThat(run.info(r.id()).actor()).isEqualTo("robot1");

            Outcome seen = run.succeeded("obs(self,at(self,kitchen))");
            assertThat(seen.messages()).isEmpty();
            Outcome notSeen = run.failed("obs(self,at(self,moon))", ActionStatus.FAIL_POSTCONDITIONS);
            assertThat(notSeen.messages()).as("obs runs no action").isEmpty();
        }
    }

    @Test
    void aGoalThatAlreadyHoldsSucceedsWithoutRunningAnything() {
        try (ScriptRun run = start("at(self,kitchen)")) {
            Outcome o = run.succeeded("at(self,kitchen)");
            assertThat(o.messages()).isEmpty();
            assertThat(run.gm().getGoal(o.id()).getContextTree().getChildren()).isEmpty();
        }
    }

    @Test
    void noCandidateFailsWithNotFound() {
        try (ScriptRun run = start()) {
            Outcome o = run.failed("flying(self)", ActionStatus.FAIL_NOTFOUND);
            assertThat(o.failCondition()).contains("flying(self)");
            run.failed("noSuchActionOrState(self, 1, 2)", ActionStatus.FAIL_NOTFOUND);
        }
    }

    @Test
    void allCandidatesForbiddenFailsWithForbidden() {
        try (ScriptRun run = start(b -> b.badAction("walk").badAction("crawl"))) {
            Outcome o = run.failed("at(self,kitchen)", ActionStatus.FAIL_FORBIDDEN);
            assertThat(o.messages()).isEmpty();
        }
        try (ScriptRun run = start(b -> b.badState("at(self,lava)"))) {
            run.failed("at(self,lava)", ActionStatus.FAIL_FORBIDDEN);
            assertThat(run.succeeded("at(self,beach)").messages()).containsExactly("crawl self to beach");
        }
    }

    @Test
    void aForbiddenCandidateIsSetAside() {
        try (ScriptRun run = start(b -> b.badAction("walk"), "at(self,hallway)")) {
            assertThat(run.succeeded("at(self,kitchen)").messages()).containsExactly("crawl self to kitchen");
        }
    }

    @Test
    void noPermissibleCandidateFailsWithPreconditions() {
        try (ScriptRun run = start(b -> b.badAction("force"))) {
            Outcome o = run.failed("unlocked(safe)", ActionStatus.FAIL_PRECONDITIONS);
            assertThat(o.messages()).isEmpty();
        }
        try (ScriptRun run = start(b -> b.badAction("force"), "key(safe)")) {
            run.succeeded("unlocked(safe)");
        }
    }

    @Test
    void anActionThatDoesNotReachTheGoalFailsWithPostconditions() {
        try (ScriptRun run = start()) {
            Outcome o = run.failed("open(door)", ActionStatus.FAIL_POSTCONDITIONS);
            assertThat(o.messages()).containsExactly("pretending to open door");
            assertThat(o.failCondition()).isEqualTo("not(open(door))");
        }
    }

    @Test
    void aCustomSelectorChoosesAmongThePermissibleCandidates() {
        List<List<String>> offered = new CopyOnWriteArrayList<>();
        ActionSelector lowest = (goal, candidates, state) -> {
            List<String> names = new ArrayList<>();
            for (ActionDatabase.Candidate c : candidates) {
                names.add(c.entry().getName());
            }
            offered.add(names);
            ActionDatabase.Candidate worst = candidates.get(0);
            for (ActionDatabase.Candidate c : candidates) {
                if (c.entry().getBenefit() - c.entry().getCost() < worst.entry().getBenefit() - worst.entry().getCost()) {
                    worst = c;
                }
            }
            return worst;
        };
        try (ScriptRun run = start(b -> b.selector(lowest), "at(self,hallway)")) {
            assertThat(run.succeeded("at(self,kitchen)").messages()).containsExactly("crawl self to kitchen");
            assertThat(offered).containsExactly(List.of("walk", "crawl"));
        }
        try (ScriptRun run = start(b -> b.selector(lowest))) {
            run.succeeded("at(self,kitchen)");
            assertThat(offered.get(1)).as("walk's preconditions do not hold: not offered").containsExactly("crawl");
        }
    }

    @Test
    void aSelectorChoosingNothingFailsTheGoalWithForbidden() {
        try (ScriptRun run = start(b -> b.selector((goal, candidates, state) -> null))) {
            Outcome o = run.failed("at(self,kitchen)", ActionStatus.FAIL_FORBIDDEN);
            assertThat(o.messages()).isEmpty();
        }
    }

    @Test
    void goalStepsInsideScripts() {
        try (ScriptRun run = start("at(self,hallway)")) {
            Outcome o = run.succeeded("tour()");
            assertThat(o.messages()).containsExactly("walk self to kitchen", "crawl self to garden");
            Outcome g = run.succeeded("goalInside()");
            assertThat(g.messages()).hasSize(3);
            assertThat(g.messages().get(0)).startsWith("no way to fly: ").contains("flying(self)");
            assertThat(g.messages()).endsWith("blue wall", "wall painted");
        }
    }

    // ------------------------------------------------------------------ multi-agent

    @Test
    void actorPrefixesAndPerActorEffects() {
        try (ScriptRun run = start(b -> b.agentName("leader"))) {
            Outcome o = run.succeeded("teamUp()");
            assertThat(o.messages()).containsExactly("robot1 stands up", "robot2 stands up", "robot3 stands up",
                    "leader stands up", "everybody is standing");
            for (String who : List.of("robot1", "robot2", "robot3", "leader")) {
                assertThat(run.holds("standing(" + who + ")")).as(who).isTrue();
            }
            assertThat(run.holds("standing(self)")).isFalse();
        }
    }

    @Test
    void aVariableActorPrefixOnActAndGoalCalls() {
        try (ScriptRun run = start()) {
            Outcome o = run.succeeded("delegate(helper7)");
            assertThat(o.messages()).containsExactly("helper7 stands up", "crawl helper7 to kitchen",
                    "delegated to helper7, I am self");
            assertThat(run.holds("standing(helper7)")).isTrue();
            assertThat(run.holds("at(helper7,kitchen)")).isTrue();
            assertThat(run.holds("at(self,kitchen)")).isFalse();
        }
    }

    // ------------------------------------------------------------------ ids, info, listeners, joins, statuses

    @Test
    void goalIdsIncreaseInSubmissionOrder() {
        try (ScriptRun run = start()) {
            long a = run.submit("walkForward()");
            long b = run.submit("walkForward()");
            long c = run.submit("flying(self)");
            assertThat(b).isGreaterThan(a);
            assertThat(c).isGreaterThan(b);
            run.join(a);
            run.join(b);
            run.join(c);
            assertThat(run.gm().getGoals()).extracting(GoalInfo::id).containsExactly(a, b, c);
        }
    }

    @Test
    void goalInfoFieldsAndTimes() {
        try (ScriptRun run = start()) {
            long before = System.currentTimeMillis();
            Gate gate = new Gate();
            run.gm().registerComponent(gate);
            long id = run.submit("gated(self)");
            assertThat(gate.awaitReached("g", 5_000)).isTrue();
            GoalInfo active = run.info(id);
            assertThat(active.status()).isEqualTo(GoalStatus.ACTIVE);
            assertThat(active.actionStatus()).isEqualTo(ActionStatus.PROGRESS);
            assertThat(active.started()).isGreaterThanOrEqualTo(active.submitted());
            assertThat(active.ended()).isZero();
            assertThat(active.failCondition()).isNull();
            gate.open("g");
            run.join(id);
            long after = System.currentTimeMillis();
            GoalInfo done = run.info(id);
            assertThat(done.id()).isEqualTo(id);
            assertThat(done.goal()).isEqualTo("gated(self)");
            assertThat(done.actor()).isEqualTo("self");
            assertThat(done.type()).isEqualTo(ExecutionType.ACT);
            assertThat(done.status()).isEqualTo(GoalStatus.SUCCEEDED);
            assertThat(done.actionStatus()).isEqualTo(ActionStatus.SUCCESS);
            assertThat(done.failCondition()).isNull();
            assertThat(done.submitted()).isBetween(before, after);
            assertThat(done.started()).isBetween(done.submitted(), after);
            assertThat(done.ended()).isBetween(done.started() + 250, after);

            Outcome f = run.failed("open(door)", ActionStatus.FAIL_POSTCONDITIONS);
            GoalInfo failedInfo = run.info(f.id());
            assertThat(failedInfo.failCondition()).isEqualTo("not(open(door))");
            assertThat(failedInfo.status()).isEqualTo(GoalStatus.FAILED);
        }
    }

    @Test
    void listenersSeePendingActiveAndOneTerminalStatus() {
        try (ScriptRun run = start()) {
            Map<Long, List<GoalStatus>> seen = new ConcurrentHashMap<>();
            run.gm().addGoalListener(g -> seen.computeIfAbsent(g.id(), k -> new CopyOnWriteArrayList<>()).add(g.status()));
            long ok = run.submit("walkForward()");
            long bad = run.submit("flying(self)");
            run.join(ok);
            run.join(bad);
            ScriptRun.awaitTerminalEvent(seen.get(ok), 2_000);
            ScriptRun.awaitTerminalEvent(seen.get(bad), 2_000);
            assertThat(seen.get(ok)).containsExactly(GoalStatus.PENDING, GoalStatus.ACTIVE, GoalStatus.SUCCEEDED);
            assertThat(seen.get(bad)).containsExactly(GoalStatus.PENDING, GoalStatus.ACTIVE, GoalStatus.FAILED);
        }
    }

    @Test
    void joinOnGoalReturnsTheCurrentStatusWhenItTimesOut() {
        try (ScriptRun run = start()) {
            long id = run.submit("slow(self,2000)");
            long t0 = System.nanoTime();
            GoalStatus s = run.gm().joinOnGoal(id, 200);
            long ms = (System.nanoTime() - t0) / 1_000_000;
            assertThat(s).isIn(GoalStatus.PENDING, GoalStatus.ACTIVE);
            assertThat(ms).isBetween(150L, 1_000L);
            assertThat(run.gm().joinOnGoal(9_999, 100)).isEqualTo(GoalStatus.UNKNOWN);
            run.gm().cancelGoal(id);
        }
    }

    @Test
    void statusesOfUnknownGoals() {
        try (ScriptRun run = start()) {
            assertThat(run.gm().getGoalStatus(12345)).isEqualTo(GoalStatus.UNKNOWN);
            assertThat(run.gm().getActionStatus(12345)).isEqualTo(ActionStatus.UNKNOWN);
            assertThat(run.gm().cancelGoal(12345)).isFalse();
            assertThat(run.gm().suspendGoal(12345)).isFalse();
            assertThat(run.gm().resumeGoal(12345)).isFalse();
        }
    }

    @Test
    void theContextTreeRecordsEveryActionWithItsStatus() {
        try (ScriptRun run = start()) {
            Outcome o = run.succeeded("outer()");
            ContextRecord root = run.gm().getGoal(o.id()).getContextTree();
            assertThat(root.getKind()).isEqualTo(ContextRecord.Kind.GOAL);
            assertThat(root.getChildren()).hasSize(1);
            ContextRecord outer = root.getChildren().get(0);
            assertThat(outer.getKind()).isEqualTo(ContextRecord.Kind.ACTION);
            assertThat(outer.getText()).isEqualTo("outer(self)");
            assertThat(outer.getStatus()).isEqualTo(ActionStatus.SUCCESS);
            assertThat(outer.getEnded()).isGreaterThanOrEqualTo(outer.getStarted());
            List<ContextRecord> kids = outer.getChildren();
            assertThat(kids).extracting(ContextRecord::getKind).containsExactly(ContextRecord.Kind.ACTION,
                    ContextRecord.Kind.ACTION, ContextRecord.Kind.ASYNC);
            assertThat(kids.get(0).getText()).isEqualTo("inner(self,1)");
            assertThat(kids.get(0).getStatus()).isEqualTo(ActionStatus.SUCCESS);
            assertThat(kids.get(1).getText()).isEqualTo("inner(self,0)");
            assertThat(kids.get(1).getStatus()).isEqualTo(ActionStatus.FAIL_PRECONDITIONS);
            assertThat(kids.get(1).getFailCondition()).hasToString("zero(n)");
            ContextRecord async = kids.get(2);
            assertThat(async.getStatus()).isEqualTo(ActionStatus.SUCCESS);
            assertThat(async.getChildren()).extracting(ContextRecord::getText).containsExactly("inner(self,2)");
        }
    }

    @Test
    void whenAJoinReturnsTheRootOfTheContextTreeHasEndedToo() {
        try (ScriptRun run = start()) {
            for (int i = 0; i < 300; i++) {
                long id = run.submit(i % 2 == 0 ? "outer()" : "inner(self,0)");
                GoalStatus s = run.gm().joinOnGoal(id, 10_000);
                ContextRecord root = run.gm().getGoal(id).getContextTree();
                assertThat(root.getStatus()).as("goal %d %s: its root record", id, s)
                        .isEqualTo(s == GoalStatus.SUCCEEDED ? ActionStatus.SUCCESS : ActionStatus.FAIL_PRECONDITIONS);
                assertThat(root.getEnded()).isPositive();
            }
        }
    }

    @Test
    void aFailingListenerDoesNotDisturbTheGoals() {
        try (LogCapture log = LogCapture.of(BasicGoalManager.class); ScriptRun run = start()) {
            List<GoalStatus> seen = new CopyOnWriteArrayList<>();
            run.gm().addGoalListener(g -> {
                throw new IllegalStateException("listener bug");
            });
            run.gm().addGoalListener(g -> seen.add(g.status()));
            assertThat(run.succeeded("walkForward()").messages()).containsExactly("self walks forward");
            ScriptRun.awaitTerminalEvent(seen, 2_000);
            assertThat(seen).containsExactly(GoalStatus.PENDING, GoalStatus.ACTIVE, GoalStatus.SUCCEEDED);
            // the broken listener was told of all three changes, and each of its failures was logged
            assertThat(log.messages()).containsExactly("WARN goal listener failed", "WARN goal listener failed",
                    "WARN goal listener failed");
            assertThat(log.thrown()).extracting(Throwable::getMessage).containsOnly("listener bug");
        }
    }

    @Test
    void aStateGoalUsesTheActorsOwnPrimitives() {
        List<String> record = new CopyOnWriteArrayList<>();
        try (ScriptRun run = ScriptRun.with().component(new io.goalmanager.testsupport.Arm("arm1", record), "agent:robot1")
                .start()) {
            run.succeeded("waved(robot1)");
            assertThat(record).containsExactly("arm1:wave(robot1)");
            assertThat(run.holds("waved(robot1)")).isTrue();
            Outcome o = run.succeeded("goal(robot1,waved(robot1))");
            assertThat(run.info(o.id()).actor()).isEqualTo("robot1");
        }
    }

    @Test
    void anotherAgentsPrimitiveIsNoCandidate() {
        List<String> record = new CopyOnWriteArrayList<>();
        try (ScriptRun run = ScriptRun.with().component(new io.goalmanager.testsupport.Arm("arm1", record), "agent:robot1")
                .start()) {
            Outcome o = run.goal("waved(robot2)");
            assertThat(o.status()).isEqualTo(GoalStatus.FAILED);
            assertThat(record).isEmpty();
            assertThat(run.holds("waved(robot2)")).isFalse();
            // both readings fit docs/semantics.md#state-goals: robot1's primitive unifies with the goal (a "candidate", so
            // FAIL_PRECONDITIONS), but it is not available to robot2 at all (so FAIL_NOTFOUND)
            assertThat(o.actionStatus()).as(o.toString()).isIn(ActionStatus.FAIL_NOTFOUND,
                    ActionStatus.FAIL_PRECONDITIONS);
        }
    }

    @Test
    void nullaryPredicatesAsGoalsConditionsAndEffects() {
        try (ScriptRun run = start()) {
            run.failed("needLights()", ActionStatus.FAIL_PRECONDITIONS);
            assertThat(run.succeeded("lightsOn()").messages()).containsExactly("switching");
            assertThat(run.holds("lightsOn")).isTrue();
            assertThat(run.succeeded("needLights()").messages()).containsExactly("lights are on");
            assertThat(run.succeeded("lightsOn").messages()).as("already holds").isEmpty();
            run.succeeded("darken()");
            assertThat(run.holds("lightsOn")).isFalse();
            assertThat(run.succeeded("goal(self,lightsOn())").messages()).containsExactly("switching");
            run.succeeded("obs(self,lightsOn())");
        }
    }

    @Test
    void goalAndObsFormsWithANullaryState() {
        try (ScriptRun run = start()) {
            assertThat(run.succeeded("goal(self,lightsOn)").messages()).containsExactly("switching");
            run.succeeded("obs(self,lightsOn)");
        }
    }
}
