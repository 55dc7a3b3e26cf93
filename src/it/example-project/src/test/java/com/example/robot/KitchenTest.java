package com.example.robot;

import io.goalmanager.testing.GoalManagerExtension;
import io.goalmanager.testing.TestGoalManager;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.RegisterExtension;

import static io.goalmanager.action.ActionStatus.FAIL_PRECONDITIONS;
import static io.goalmanager.testing.GoalAssertions.assertThat;

class KitchenTest {
    // a fresh Goal Manager for each test, closed after it
    @RegisterExtension
    final GoalManagerExtension gm = new GoalManagerExtension(TestGoalManager.builder()
            .scriptResource("robot/kitchen.asl")
            .prologResource("robot/kitchen.pl")
            .component(() -> new Gripper("glass")));

    @Test
    void fetchesTheMug() {
        assertThat(gm.run("holding(self,mug)"))
                .succeeded()
                .called("grasp(self,mug)")
                .believes("holding(self,mug)")
                .doesNotBelieve("on(table,mug)");
    }

    @Test
    void cannotFetchWhatIsNotOnTheTable() {
        assertThat(gm.run("fetch(self,cup)"))
                .failedWith(FAIL_PRECONDITIONS)
                .failCondition("not(on(table,cup))");
    }

    @Test
    void aSlipperyGlassStaysOnTheTable() {
        gm.state().assertFact("on(table,glass)");
        assertThat(gm.run("fetch(self,glass)"))
                .failed()
                .failConditionContains("glass slipped")
                .believes("on(table,glass)");
    }
}
