package io.goalmanager.testing;

import io.goalmanager.ScriptLoadException;
import io.goalmanager.action.ActionStatus;
import io.goalmanager.goal.GoalStatus;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

import java.time.Duration;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.catchThrowableOfType;

/** The fixture and the goal assertions: what passes, what fails, and what a failure says. */
class GoalAssertionsTest {
    private final Gripper gripper = new Gripper();
    private TestGoalManager gm;

    @BeforeEach
    void start() {
        gm = TestGoalManager.builder()
                .scriptResource("testing/kitchen.asl")
                .prologResource("testing/kitchen.pl")
                .component(gripper)
                .build();
    }

    @AfterEach
    void stop() {
        gm.close();
    }

    @Test
    void aGoalThatSucceedsPassesEveryCheckOfItsOutcome() {
        GoalRun run = gm.run("fetch(self,mug)");

        GoalAssertions.assertThat(run).succeeded()
                .hasActionStatus(ActionStatus.SUCCESS)
                .believes("holding(self,mug)")
                .doesNotBelieve("on(table,mug)")
                .called("grasp(self,mug)")
                .didNotCall("grasp(self,glass)")
                .logged("reaching for mug")
                .logged("got mug");
        assertThat(run.messages()).containsExactly("reaching for mug", "got mug");
        assertThat(gripper.grasped).containsExactly("mug");
    }

    @Test
    void aStateGoalIsReachedByTheActionWhoseEffectItIs() {
        GoalAssertions.assertThat(gm.run("holding(self,plate)")).succeeded().called("fetch(self,plate)");
    }

    @Test
    void aFailedPreconditionIsCheckedByStatusAndFailCondition() {
        GoalRun run = gm.run("fetch(self,cup)");

        GoalAssertions.assertThat(run).failed()
                .failedWith(ActionStatus.FAIL_PRECONDITIONS)
                .failCondition("not(on(table,cup))")
                .failCondition("not( on( table , cup ) )")
                .doesNotBelieve("holding(self,cup)");
        assertThatThrownBy(() -> GoalAssertions.assertThat(run).succeeded())
                .isInstanceOf(AssertionError.class)
                .hasMessageStartingWith("expected goal " + run.id() + " fetch(self,cup) to succeed, but it FAILED with "
                        + "FAIL_PRECONDITIONS and the fail condition not(on(table,cup))");
        assertThatThrownBy(() -> GoalAssertions.assertThat(run).failedWith(ActionStatus.FAIL_POSTCONDITIONS))
                .hasMessageContaining("to fail with FAIL_POSTCONDITIONS, but it FAILED with FAIL_PRECONDITIONS");
        assertThatThrownBy(() -> GoalAssertions.assertThat(run).failCondition("not(on(table,mug))"))
                .hasMessageContaining("to have the fail condition not(on(table,mug)), but it was not(on(table,cup))");
    }

    @Test
    void theFailureMessageShowsTheContextTreeWithStatusesConditionsValuesAndTheLog() {
        GoalRun run = gm.run("setTable(self)");
        AssertionError e = catchThrowableOfType(AssertionError.class, () -> GoalAssertions.assertThat(run).succeeded());

        String m = e.getMessage();
        assertThat(m).startsWith("expected goal " + run.id() + " setTable(self) to succeed, but it FAILED");
        assertThat(m).contains("context tree:\n  goal setTable(self)  FAIL");
        // the failing step, its status, its fail condition (the exception) and its bound values
        String slipped = "exception(\"java.lang.IllegalStateException\",\"too slippery\")";
        assertThat(m).contains("\n      fetch(self,glass)  FAIL  " + slipped + "  {?thing=glass}  ");
        assertThat(m).contains("\n        grasp(self,glass)  FAIL  " + slipped + "  {?thing=glass}  ");
        assertThat(m).containsPattern("\n {6}fetch\\(self,mug\\)  SUCCESS  \\{\\?thing=mug\\}  \\d+ ms\n");
        assertThat(m).contains("\n    setTable(self)  FAIL  " + slipped + "  {!next=glass}  ");
        assertThat(m).doesNotContain("fetch(self,plate)");
        assertThat(m).contains("op:log lines of goal " + run.id() + ":\n  INFO  reaching for mug\n  INFO  got mug\n"
                + "  INFO  reaching for glass\n");
    }

    @Test
    void aFailedBeliefCheckSaysWhatTheBeliefHoldsInstead() {
        GoalRun run = gm.run("fetch(self,mug)");

        assertThatThrownBy(() -> GoalAssertions.assertThat(run).believes("holding(self,glass)"))
                .hasMessageStartingWith("expected the belief to hold holding(self,glass) after goal " + run.id()
                        + " fetch(self,mug), but it does not; it holds holding(self,mug)");
        assertThatThrownBy(() -> GoalAssertions.assertThat(run).believes("broken(glass)"))
                .hasMessageContaining("it holds no broken/1 at all");
        assertThatThrownBy(() -> GoalAssertions.assertThat(run).as("after fetching").doesNotBelieve("on(table,glass)"))
                .hasMessageStartingWith("[after fetching] expected the belief not to hold on(table,glass)");
    }

    @Test
    void aGoalThatDoesNotEndInTimeFailsTheWaitWithWhereItWasAndIsCancelled() {
        long t0 = System.nanoTime();
        AssertionError e = catchThrowableOfType(AssertionError.class, () -> gm.run("wait(self)", Duration.ofMillis(300)));

        assertThat(Duration.ofNanos(System.nanoTime() - t0)).isLessThan(Duration.ofSeconds(8));
        assertThat(e.getMessage()).startsWith("goal 1 wait(self) did not end within 300 ms (it was ACTIVE); it has been cancelled\n");
        assertThat(e.getMessage()).contains("hang(self)  PROGRESS").contains("(running)").contains("INFO  waiting");
        assertThat(gm.goalManager().getGoalStatus(1)).isEqualTo(GoalStatus.CANCELED);
    }

    @Test
    void aSimulationChangesOnlyItsOwnCopyOfTheState() {
        GoalRun run = gm.simulate("fetch(self,mug)");

        GoalAssertions.assertThat(run).succeeded().believes("holding(self,mug)");
        assertThat(gm.believes("holding(self,mug)")).isFalse();
        assertThat(gm.believes("on(table,mug)")).isTrue();
    }

    @Test
    void scriptsThatDoNotLoadFailTheBuildWithFileLineAndColumn() {
        assertThatThrownBy(() -> TestGoalManager.builder().scriptText("broken.asl", "() = oops() {\n  act:x(;\n}\n").build())
                .isInstanceOf(ScriptLoadException.class)
                .hasMessageStartingWith("broken.asl:2:");
        assertThatThrownBy(() -> TestGoalManager.builder().scriptResource("testing/nothing-here.asl").build())
                .isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("no class path resource testing/nothing-here.asl");
    }

    @Test
    void factsAndPrologTextAndComponentSuppliersGoIntoEachGoalManager() {
        TestGoalManager.Builder setup = TestGoalManager.builder()
                .scriptResource("testing/kitchen.asl")
                .prologText("on(table, cup).\nfragile(X) :- glassware(X).\n")
                .fact("glassware(cup)")
                .component(Gripper::new);
        try (TestGoalManager a = setup.build(); TestGoalManager b = setup.build()) {
            GoalAssertions.assertThat(a.run("fetch(self,cup)")).succeeded().believes("fragile(cup)");
            assertThat(b.believes("on(table,cup)")).isTrue();
            assertThat(b.believes("holding(self,cup)")).isFalse();
        }
    }

    @Test
    void longLogsAndLongLoopsAreCutShortInTheReport() {
        try (TestGoalManager t = TestGoalManager.builder().scriptText("chatty.asl", """
                () = chatty() {
                    for (!i = 0; !i lt 250; !i++) {
                        op:log("info", "line !i");
                        act:nothing();
                    }
                    exit(FAIL, tooChatty());
                }
                () = nothing() {
                }
                """).build()) {
            GoalRun run = t.run("chatty(self)");

            GoalAssertions.assertThat(run).failCondition("tooChatty()");
            assertThat(run.logs()).hasSize(250);
            assertThat(run.report())
                    .contains("\n  ... 50 earlier lines not shown\n  INFO  line 50\n")
                    .endsWith("  INFO  line 249\n")
                    .contains("(50 earlier steps not kept)");
        }
    }
}
