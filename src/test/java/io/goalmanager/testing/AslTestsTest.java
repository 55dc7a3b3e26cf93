package io.goalmanager.testing;

import io.goalmanager.testsupport.JUnitRun;
import org.junit.jupiter.api.DynamicNode;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestFactory;

import java.time.Duration;
import java.util.List;
import java.util.Map;
import java.util.function.Function;
import java.util.stream.Collectors;
import java.util.stream.Stream;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

/** ASL test actions as JUnit dynamic tests: which become tests, which pass, and what a failure says. */
class AslTestsTest {
    /** Run through {@link JUnitRun} only: some of its tests fail on purpose. */
    @JUnitRun.Only
    static class KitchenScripts {
        @TestFactory
        Stream<DynamicNode> asl() {
            return AslTests.fromResources("testing/asl-tests", TestGoalManager.builder()
                    .scriptResource("testing/kitchen.asl")
                    .prologResource("testing/kitchen.pl")
                    .component(Gripper::new)
                    .timeout(Duration.ofSeconds(1)));
        }
    }

    @Test
    void eachTestActionIsOneTestThatPassesWhenItsGoalSucceeds() {
        Map<String, JUnitRun.Result> results = JUnitRun.run(KitchenScripts.class).stream()
                .collect(Collectors.toMap(JUnitRun.Result::path, Function.identity()));

        assertThat(results.keySet()).containsExactlyInAnyOrder(
                "asl() / kitchen_test.asl / testFetchesTheMug (the mug ends up in the gripper)",
                "asl() / kitchen_test.asl / testGlassSlips",
                "asl() / kitchen_test.asl / test_plate_by_default",
                "asl() / kitchen_test.asl / testNeedsAThing",
                "asl() / kitchen_test.asl / testWaitsForever",
                "asl() / broken_test.asl does not load");
        assertThat(results.get("asl() / kitchen_test.asl / testFetchesTheMug (the mug ends up in the gripper)").passed()).isTrue();
        assertThat(results.get("asl() / kitchen_test.asl / test_plate_by_default").passed()).isTrue();
    }

    @Test
    void aFailingTestActionShowsItsFileTheContextTreeAndTheLog() {
        JUnitRun.Result slips = find("testGlassSlips");

        assertThat(slips.passed()).isFalse();
        assertThat(slips.error()).isInstanceOf(AssertionError.class);
        assertThat(slips.message())
                .containsPattern("^\\[\\S*kitchen_test\\.asl:11:1 testGlassSlips\\] expected goal 1 testGlassSlips\\(self\\) to "
                        + "succeed, but it FAILED with FAIL and the fail condition exception")
                .contains("\n    testGlassSlips(self)  FAIL  exception(")
                .contains("\n      fetch(self,glass)  FAIL  exception(")
                .contains("{?thing=glass}")
                .contains("op:log lines of goal 1:\n  INFO  trying the glass\n  INFO  reaching for glass\n");
    }

    @Test
    void whatCannotRunIsAFailingTestThatSaysWhy() {
        assertThat(find("testNeedsAThing").message())
                .endsWith("kitchen_test.asl:21:1: test action testNeedsAThing takes inputs without defaults (?thing); "
                        + "a test action takes none but ?actor");
        assertThat(find("broken_test.asl does not load").message())
                .contains("broken_test.asl does not load:\n")
                .containsPattern("broken_test\\.asl:5:\\d+: ");
        assertThat(find("testWaitsForever").message())
                .startsWith("goal 1 testWaitsForever(self) did not end within 1000 ms (it was ACTIVE); it has been cancelled")
                .contains("hang(self)  PROGRESS");
    }

    @Test
    void aFolderWithoutTestActionsIsAFailureNotAnEmptyPass() throws Exception {
        List<DynamicNode> nodes = AslTests.fromPath(java.nio.file.Path.of("src/test/resources/testing/asl-tests/helpers.asl"),
                TestGoalManager.builder()).toList();

        assertThat(nodes).singleElement().isInstanceOf(DynamicTest.class);
        DynamicTest only = (DynamicTest) nodes.get(0);
        assertThat(only.getDisplayName()).isEqualTo("no test actions");
        assertThatThrownBy(() -> only.getExecutable().execute()).isInstanceOf(AssertionError.class)
                .hasMessageStartingWith("1 .asl file(s) but no test action found (test actions are named test, testX..., ")
                .hasMessageEndingWith("helpers.asl)");
    }

    @Test
    void testNamesAreTestOrTestFollowedByACapitalADigitOrAnUnderscore() {
        assertThat(List.of("test", "testA", "test1", "test_a", "testPicksUpMug")).allMatch(AslTests::isTestName);
        assertThat(List.of("testify", "tests", "atest", "Test", "tes")).noneMatch(AslTests::isTestName);
    }

    private static List<JUnitRun.Result> cached;

    private static synchronized JUnitRun.Result find(String name) {
        if (cached == null) {
            cached = JUnitRun.run(KitchenScripts.class);
        }
        return cached.stream().filter(r -> r.displayName().equals(name)).findFirst()
                .orElseThrow(() -> new AssertionError("no test " + name + " in " + cached));
    }
}
