package io.goalmanager.docs;

import io.goalmanager.testing.TestGoalManager;
import org.junit.jupiter.api.Test;

import static io.goalmanager.testing.GoalAssertions.assertThat;

/** The code of docs/testing.md that is not a file of the example project (DocSnippetsTest checks the page). */
class TestingExamples {
    @Test
    void withoutTheExtension() {
        // docs:begin try-with-resources
        try (TestGoalManager gm = TestGoalManager.builder()
                .scriptText("greet.asl", "() = greet() { op:log(\"info\", \"hello\"); }")
                .build()) {
            assertThat(gm.run("greet(self)")).succeeded().logged("hello");
        }
        // docs:end try-with-resources
    }
}
