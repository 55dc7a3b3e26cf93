package io.goalmanager.testing;

import io.goalmanager.testsupport.JUnitRun;
import io.goalmanager.testsupport.LiveThreads;
import io.goalmanager.testsupport.ScriptRun;
import org.junit.jupiter.api.MethodOrderer;
import org.junit.jupiter.api.Order;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestMethodOrder;
import org.junit.jupiter.api.extension.RegisterExtension;

import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

/** The JUnit extension: a Goal Manager per test (or per class), closed afterwards whatever happened. */
class GoalManagerExtensionTest {
    @RegisterExtension
    final GoalManagerExtension gm = new GoalManagerExtension(TestGoalManager.builder()
            .scriptResource("testing/kitchen.asl")
            .prologResource("testing/kitchen.pl")
            .component(Gripper::new));

    @Test
    void runsGoalsOnTheTestsGoalManager() {
        GoalAssertions.assertThat(gm.run("fetch(self,mug)")).succeeded();
        assertThat(gm.believes("holding(self,mug)")).isTrue();
        assertThat(gm.logs()).extracting(LogLine::message).containsExactly("reaching for mug", "got mug");
    }

    @Test
    void aTestMayTakeTheGoalManagerAsAParameter(TestGoalManager t) {
        assertThat(t).isSameAs(gm.get());
        assertThat(t.believes("on(table,mug)")).isTrue();
    }

    /** Run through {@link JUnitRun} only: one of its tests fails on purpose. */
    @JUnitRun.Only
    static class PerTestCase {
        static final List<TestGoalManager> SEEN = new CopyOnWriteArrayList<>();

        @RegisterExtension
        final GoalManagerExtension gm = new GoalManagerExtension(TestGoalManager.builder()
                .agentName("pertest")
                .scriptResource("testing/kitchen.asl")
                .prologResource("testing/kitchen.pl")
                .component(Gripper::new));

        @Test
        void leavesAGoalRunning() {
            SEEN.add(gm.get());
            assertThat(gm.believes("holding(pertest,X)")).isFalse();
            gm.state().assertFact("holding(pertest,spoon)");
            gm.submit("wait(pertest)");
        }

        @Test
        void failsAnAssertion() {
            SEEN.add(gm.get());
            assertThat(gm.believes("holding(pertest,X)")).isFalse();
            gm.state().assertFact("holding(pertest,spoon)");
            GoalAssertions.assertThat(gm.run("fetch(pertest,glass)")).succeeded();
        }
    }

    @Test
    void eachTestGetsAFreshGoalManagerThatIsClosedAfterItEvenWhenItFailed() {
        PerTestCase.SEEN.clear();
        List<JUnitRun.Result> results = JUnitRun.run(PerTestCase.class);

        assertThat(results).hasSize(2);
        assertThat(results).filteredOn(r -> r.displayName().equals("leavesAGoalRunning()")).allMatch(JUnitRun.Result::passed);
        assertThat(results).filteredOn(r -> r.displayName().equals("failsAnAssertion()")).singleElement()
                .satisfies(r -> assertThat(r.message()).startsWith("expected goal 1 fetch(pertest,glass) to succeed")
                        .contains("grasp(pertest,glass)  FAIL"));
        assertThat(PerTestCase.SEEN).hasSize(2).doesNotHaveDuplicates();
        for (TestGoalManager t : PerTestCase.SEEN) {
            assertThat(t.goalManager().getGoals()).allMatch(g -> g.status().isTerminated());
        }
        // closing stopped every thread the Goal Managers started
        assertThat(ScriptRun.await(() -> LiveThreads.named("gm-pertest-").isEmpty(), 10_000)).as("threads %s", LiveThreads.named("gm-pertest-")).isTrue();
    }

    /** Run through {@link JUnitRun} only. */
    @TestMethodOrder(MethodOrderer.OrderAnnotation.class)
    @JUnitRun.Only
    static class PerClass {
        static final List<TestGoalManager> SEEN = new CopyOnWriteArrayList<>();

        @RegisterExtension
        static final GoalManagerExtension GM = new GoalManagerExtension(TestGoalManager.builder()
                .agentName("perclass")
                .scriptResource("testing/kitchen.asl")
                .prologResource("testing/kitchen.pl")
                .component(Gripper::new));

        @Test
        @Order(1)
        void first() {
            SEEN.add(GM.get());
            GoalAssertions.assertThat(GM.run("fetch(perclass,mug)")).succeeded();
        }

        @Test
        @Order(2)
        void second() {
            SEEN.add(GM.get());
            assertThat(GM.believes("holding(perclass,mug)")).as("what the first test did").isTrue();
        }
    }

    @Test
    void aStaticExtensionSharesOneGoalManagerAmongTheTestsOfItsClass() {
        PerClass.SEEN.clear();
        List<JUnitRun.Result> results = JUnitRun.run(PerClass.class);

        assertThat(results).hasSize(2).allMatch(JUnitRun.Result::passed);
        assertThat(PerClass.SEEN).hasSize(2);
        assertThat(PerClass.SEEN.get(0)).isSameAs(PerClass.SEEN.get(1));
        assertThat(ScriptRun.await(() -> LiveThreads.named("gm-perclass-").isEmpty(), 10_000)).isTrue();
    }

    @Test
    void outsideATestThereIsNoGoalManager() {
        GoalManagerExtension unused = new GoalManagerExtension(TestGoalManager.builder());
        assertThatThrownBy(unused::get).isInstanceOf(IllegalStateException.class)
                .hasMessageStartingWith("no Goal Manager now: the extension builds one for each test");
    }
}
