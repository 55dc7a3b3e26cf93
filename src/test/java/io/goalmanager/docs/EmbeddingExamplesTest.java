package io.goalmanager.docs;

import io.goalmanager.action.ActionStatus;
import io.goalmanager.goal.GoalInfo;
import io.goalmanager.goal.GoalStatus;
import io.goalmanager.testsupport.ScriptRun;
import io.goalmanager.testsupport.StdoutCapture;
import org.junit.jupiter.api.Test;

import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;

/** Runs the examples of docs/embedding.md and checks that they do what the page says. */
class EmbeddingExamplesTest {
    @Test
    void theFirstGoalIsReachedByTheComponentsAction() {
        try (StdoutCapture out = new StdoutCapture()) {
            assertThat(EmbeddingExamples.firstGoal()).isEqualTo(GoalStatus.SUCCEEDED);
            assertThat(out.lines()).containsExactly("goal 1 SUCCEEDED, holding [mug]");
        }
    }

    @Test
    void theDemoRunsFromItsFiles() {
        GoalInfo info;
        try (StdoutCapture out = new StdoutCapture()) {
            info = EmbeddingExamples.fromFiles();
            // the demo robot tells what it does; the example prints the outcome last
            assertThat(out.lines()).contains("INFO  self picks up the mug in the livingroom")
                    .endsWith("tidyUp(self) SUCCEEDED SUCCESS");
        }
        assertThat(info.goal()).isEqualTo("tidyUp(self)");
        assertThat(info.status()).isEqualTo(GoalStatus.SUCCEEDED);
        assertThat(info.actionStatus()).isEqualTo(ActionStatus.SUCCESS);
    }

    @Test
    void listenersHearOfGoalsBeliefChangesAndLogLines() throws InterruptedException {
        List<String> seen = EmbeddingExamples.listeners();
        assertThat(seen).contains("goal 1 PENDING", "goal 1 ACTIVE", "goal 1 SUCCEEDED", "ASSERT reachable(self,cup)",
                "INFO fetching cup");
        assertThat(seen.indexOf("INFO fetching cup")).isLessThan(seen.indexOf("goal 1 SUCCEEDED"));
    }

    @Test
    void loadErrorsNameFileLineAndColumn() {
        try (StdoutCapture out = new StdoutCapture()) {
            assertThat(EmbeddingExamples.scriptErrors()).startsWith("broken.asl:1:");
            assertThat(out.lines()).containsExactly("broken.asl:1:13: missing ')' after '('");
        }
        assertThat(EmbeddingExamples.buildErrors()).isEqualTo("no/such/file.asl:1:1: cannot read file: no such file");
    }

    @Test
    void threadsAreNamedAfterTheirGoalManagerAndEndOnClose() throws InterruptedException {
        assertThat(EmbeddingExamples.threads()).anyMatch(n -> n.startsWith("gm-robot1-goal-"));
        assertThat(ScriptRun.await(() -> Thread.getAllStackTraces().keySet().stream()
                .noneMatch(t -> t.isAlive() && t.getName().startsWith("gm-robot1-")), 10_000)).isTrue();
    }

    @Test
    void componentsOfOneAgentServeThatAgent() {
        assertThat(EmbeddingExamples.componentsAtRunTime()).containsExactly("cup");
    }

    @Test
    void onlyTheLastSimulatedStatesAreKept() {
        assertThat(EmbeddingExamples.simulations())
                .containsExactly("SUCCEEDED true", "released true", "state null", "cup kept true");
    }
}
