package io.goalmanager.cli;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.Options;
import io.goalmanager.goal.GoalStatus;
import io.goalmanager.testsupport.DiarcTestHelper;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestFactory;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.stream.Stream;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

/**
 * DIARC's own script library and ASL test suite, when the environment variable {@code DIARC_HOME}
 * names a DIARC checkout (a work tree of the public DIARC repository); skipped otherwise. Nothing
 * of DIARC is part of this project: the test reads the checkout where it is.
 *
 * <ul>
 * <li>{@code -check} on every {@code .asl} file: exit 0 (warnings allowed), except for the files
 *     DIARC's own grammar rejects, which may instead have errors, each at FILE:LINE:COLUMN.</li>
 * <li>Every goal of DIARC's {@code ActionScriptsComponentTest}, one Goal Manager per goal set up
 *     from the command line's flags ({@code -dbfile} the test's script, {@code -beliefinit}
 *     {@code demos.pl} and {@code agents/agents.pl}), with {@link DiarcTestHelper} as the component:
 *     the status that suite asserts.</li>
 * </ul>
 */
class DiarcCorpusTest {
    private static final String HOME = System.getenv("DIARC_HOME");
    private static final String TESTS = "core/src/test/resources/config/edu/tufts/hrilab/action/asl/";
    private static final String BELIEF = "core/src/main/resources/config/edu/tufts/hrilab/belief/";

    /** The files DIARC's own parser (its ASL.g4) does not accept: documentation fragments, broken files. */
    private static final Set<String> NOT_DIARC_GRAMMAR = Set.of(
            "core/src/main/java/edu/tufts/hrilab/action/doc/asl/and-or.asl",
            "core/src/main/java/edu/tufts/hrilab/action/doc/asl/for.asl",
            "core/src/main/java/edu/tufts/hrilab/action/doc/asl/foreach.asl",
            "core/src/main/java/edu/tufts/hrilab/action/doc/asl/if.asl",
            "core/src/main/java/edu/tufts/hrilab/action/doc/asl/not.asl",
            "core/src/main/java/edu/tufts/hrilab/action/doc/asl/template.asl",
            "core/src/main/java/edu/tufts/hrilab/action/doc/asl/trycatch.asl",
            "core/src/main/java/edu/tufts/hrilab/action/doc/asl/while.asl",
            "core/src/main/resources/config/edu/tufts/hrilab/action/asl/domains/unity/space_station.asl",
            "core/src/main/resources/config/edu/tufts/hrilab/action/asl/domains/unity/space_station_llm_llama_finetuned_autonomy.asl",
            "core/src/main/resources/config/edu/tufts/hrilab/action/asl/fetch/fetch_actions.asl",
            "core/src/main/resources/config/edu/tufts/hrilab/action/asl/pr2/pr2_clean_actions.asl",
            "core/src/main/resources/config/edu/tufts/hrilab/action/asl/tower/boardElevator.asl",
            "core/src/test/resources/config/edu/tufts/hrilab/action/asl/trycatch_tests.asl");

    /** DIARC's ActionScriptsComponentTest: script, goal, the status it asserts ("" for the finally test). */
    private static final String[][] GOALS = {
        {"actor_dynamic_setting.asl", "runTest(self:agent)", "SUCCEEDED"},
        {"javaObjects.asl", "javaMethodsTest(self:agent)", "SUCCEEDED"},
        {"javaObjects.asl", "controlTestWithJavaMethods(self:agent)", "SUCCEEDED"},
        {"sti_tests.asl", "stiTests(self:agent)", "SUCCEEDED"},
        {"bug-399.asl", "loop(self:agent)", "SUCCEEDED"},
        {"for-each.asl", "forEachTest(self:agent)", "SUCCEEDED"},
        {"for-loop.asl", "test(self:agent)", "SUCCEEDED"},
        {"strings.asl", "stringTest(self:agent)", "SUCCEEDED"},
        {"strings.asl", "concatStringTest(self:agent)", "SUCCEEDED"},
        {"testluca.asl", "testLuca(self:agent)", "SUCCEEDED"},
        {"trycatch_tests.asl", "tryCatchTestSuccess(self:agent)", "SUCCEEDED"},
        {"trycatch_tests.asl", "tryCatchTestFail(self:agent)", "FAILED"},
        {"trycatch_tests.asl", "finallyTest1(self:agent)", "FAILED"},
        {"trycatch_tests.asl", "finallyTest2(self:agent)", "FAILED"},
        {"trycatch_tests.asl", "finallyTest3(self:agent)", "FAILED"},
        {"trycatch_tests.asl", "finallyTest4(self:agent)", "FAILED"},
        {"trycatch_tests.asl", "finallyTest5(self:agent)", ""},
        {"controlTest.asl", "test1(self:agent)", "SUCCEEDED"},
        {"controlTest.asl", "test2(self:agent)", "SUCCEEDED"},
        {"controlTest.asl", "test2(self:agent)", "SUCCEEDED"},
        {"controlTest.asl", "test4(self:agent)", "SUCCEEDED"},
        {"async_tests.asl", "asyncTest(self:agent)", "SUCCEEDED"},
        {"async_tests.asl", "asyncTest2(self:agent)", "SUCCEEDED"},
        {"async_tests.asl", "exitTest(self:agent)", "SUCCEEDED"},
        {"multiple-returns-test.asl", "test(self:agent)", "SUCCEEDED"},
        {"observation_tests.asl", "observationTest(self:agent)", "SUCCEEDED"},
        {"tsc_tests.asl", "runPassTest1(self:agent)", "SUCCEEDED"},
        {"tsc_tests.asl", "runFailTest1(self:agent)", "FAILED"},
        {"tsc_tests.asl", "runFailTest2(self:agent)", "FAILED"},
        {"tsc_tests.asl", "runBooleanTest(self:agent)", "SUCCEEDED"},
        // DIARC's test registers its helper for agent hugo only for these two
        {"tsc_tests.asl", "runFailTest3(self:agent)", "FAILED", "agent:hugo"},
        {"tsc_tests.asl", "runPassTest2(self:agent)", "SUCCEEDED", "agent:hugo"},
        {"asl_signature_tests.asl", "successTests(self:agent)", "SUCCEEDED"},
    };

    private static Path home;

    /** Skips the calling test, with the reason, unless DIARC_HOME names a DIARC checkout. */
    private static void diarcCheckout() {
        assumeTrue(HOME != null && !HOME.isBlank(), "DIARC_HOME is not set: set it to a DIARC checkout (a work tree)"
                + " to check DIARC's scripts and run its ASL test suite");
        home = Path.of(HOME);
        assumeTrue(Files.isDirectory(home.resolve(TESTS)), "DIARC_HOME=" + HOME + " is not a DIARC checkout (no " + TESTS + ")");
    }

    /** Reported as skipped, with the reason, when there is no checkout (the factories below then give no tests). */
    @Test
    void diarcHomeNamesADiarcCheckout() {
        diarcCheckout();
        assertThat(home.resolve(BELIEF + "demos.pl")).isRegularFile();
        assertThat(home.resolve(BELIEF + "agents/agents.pl")).isRegularFile();
    }

    @TestFactory
    Stream<DynamicTest> everyScriptOfDiarcsGrammarLoads() throws IOException {
        diarcCheckout();
        List<Path> files;
        try (Stream<Path> s = Files.walk(home)) {
            files = s.filter(p -> p.toString().endsWith(".asl") && Files.isRegularFile(p)).sorted().toList();
        }
        assertThat(files).hasSizeGreaterThanOrEqualTo(100);
        List<DynamicTest> tests = new ArrayList<>();
        for (Path f : files) {
            String rel = home.relativize(f).toString().replace('\\', '/');
            tests.add(DynamicTest.dynamicTest(rel, () -> {
                CheckCommandTest.Run r = CheckCommandTest.check(f);
                if (NOT_DIARC_GRAMMAR.contains(rel)) {
                    if (r.code() != 0) {
                        assertThat(r.out()).filteredOn(line -> !line.contains(": warning: ")).isNotEmpty()
                                .allSatisfy(line -> assertThat(line).matches(java.util.regex.Pattern.quote(f.toString())
                                        + ":\\d+:\\d+: .+"));
                    }
                } else {
                    assertThat(r.code()).as("%s", r.out()).isZero();
                }
            }));
        }
        return tests.stream();
    }

    @TestFactory
    Stream<DynamicTest> everyGoalOfDiarcsAslTestSuiteEndsAsItAsserts() {
        diarcCheckout();
        List<DynamicTest> tests = new ArrayList<>();
        for (String[] g : GOALS) {
            tests.add(DynamicTest.dynamicTest(g[0] + " " + g[1], () -> runGoal(g)));
        }
        return tests.stream();
    }

    private static void runGoal(String[] g) {
        Options o = Options.parse("-dbfile", home.resolve(TESTS + g[0]).toString(),
                "-beliefinit", home.resolve(BELIEF + "demos.pl").toString(),
                "-beliefinit", home.resolve(BELIEF + "agents/agents.pl").toString());
        DiarcTestHelper helper = new DiarcTestHelper();
        GoalManagerImpl.Builder b = o.toBuilder();
        if (g.length > 3) {
            b.component(helper, g[3]);
        } else {
            b.component(helper);
        }
        try (GoalManagerImpl gm = b.build()) {
            long id = gm.submitGoal(g[1]);
            GoalStatus s = gm.joinOnGoal(id, 60_000);
            if (g[2].isEmpty()) {
                assertThat(helper.testStrings).as("the finally block ran").containsExactly("finallyTest5");
            } else {
                assertThat(s).as("%s: %s", g[1], gm.getGoals()).isEqualTo(GoalStatus.valueOf(g[2]));
            }
        }
    }
}
