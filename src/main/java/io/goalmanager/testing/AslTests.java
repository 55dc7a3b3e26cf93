package io.goalmanager.testing;

import io.goalmanager.asl.AslLoader;
import io.goalmanager.asl.LoadResult;
import io.goalmanager.asl.ast.ActionDefinition;
import io.goalmanager.asl.ast.Role;
import io.goalmanager.operators.StandardOperators;
import org.junit.jupiter.api.DynamicContainer;
import org.junit.jupiter.api.DynamicNode;
import org.junit.jupiter.api.DynamicTest;

import java.net.URI;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.stream.Collectors;
import java.util.stream.Stream;

/**
 * Test actions written in ASL, run as JUnit 5 dynamic tests: one container per {@code .asl} file,
 * one test per test action.
 *
 * <pre>{@code
 * class ScriptTests {
 *     @TestFactory
 *     Stream<DynamicNode> asl() {
 *         return AslTests.fromResources("asl-tests", TestGoalManager.builder()
 *                 .scriptResource("asl/robot.asl")
 *                 .component(Robot::new));
 *     }
 * }
 * }</pre>
 *
 * <p><b>The rule</b>: every {@code .asl} file under the folder is read; its <em>test actions</em>
 * are the actions whose name is {@code test} or starts with {@code test} followed by an upper-case
 * letter, a digit or {@code _} ({@code testPicksUpMug}, {@code test_pick_up}; not
 * {@code testify}). A test action takes no inputs but {@code ?actor} (or only inputs with
 * defaults). Each one runs in a Goal Manager of its own, built by {@code setup} with the test's
 * file loaded too, as the goal {@code NAME(AGENT)}; the test passes when that goal succeeds, and
 * fails with the goal's report (context tree, {@code op:log} lines) otherwise, or when it does not
 * end within the setup's timeout. A file that does not load is a failing test that lists its errors;
 * a test action with inputs that need values is a failing test that says so, and so is a folder
 * without any test action.
 */
public final class AslTests {
    private AslTests() {
    }

    /** The test actions of the {@code .asl} files under a class path folder ({@code src/test/resources/FOLDER}). */
    public static Stream<DynamicNode> fromResources(String folder, TestGoalManager.Builder setup) {
        Objects.requireNonNull(setup, "setup");
        return nodes(ScriptSource.fromResource(loader(), folder, ".asl"), setup);
    }

    /** The test actions of a script file, or of the {@code .asl} files under a folder. */
    public static Stream<DynamicNode> fromPath(Path fileOrFolder, TestGoalManager.Builder setup) {
        Objects.requireNonNull(setup, "setup");
        return nodes(ScriptSource.fromPath(fileOrFolder, ".asl"), setup);
    }

    /** True for the names of test actions: {@code test}, {@code testX...}, {@code test0...}, {@code test_...}. */
    public static boolean isTestName(String actionName) {
        if (!actionName.startsWith("test")) {
            return false;
        }
        if (actionName.length() == 4) {
            return true;
        }
        char c = actionName.charAt(4);
        return Character.isUpperCase(c) || Character.isDigit(c) || c == '_';
    }

    private static ClassLoader loader() {
        ClassLoader cl = Thread.currentThread().getContextClassLoader();
        return cl != null ? cl : AslTests.class.getClassLoader();
    }

    private static Stream<DynamicNode> nodes(List<ScriptSource> files, TestGoalManager.Builder setup) {
        AslLoader parser = new AslLoader(loader(), StandardOperators.database()::has);
        List<DynamicNode> out = new ArrayList<>();
        for (ScriptSource file : files) {
            LoadResult r = parser.load(file.text(), file.name());
            String fileName = shortName(file.name());
            if (!r.ok()) {
                String errors = r.errors().stream().map(Object::toString).collect(Collectors.joining("\n"));
                out.add(DynamicTest.dynamicTest(fileName + " does not load", file.uri(), () -> {
                    throw new AssertionError(file.name() + " does not load:\n" + errors);
                }));
                continue;
            }
            List<DynamicNode> tests = new ArrayList<>();
            for (ActionDefinition d : r.definitions()) {
                if (isTestName(d.name())) {
                    tests.add(test(file, d, setup));
                }
            }
            if (!tests.isEmpty()) {
                out.add(DynamicContainer.dynamicContainer(fileName, file.uri(), tests.stream()));
            }
        }
        if (out.isEmpty()) {
            // a misspelt folder or test name would otherwise pass with nothing run
            String where = files.isEmpty() ? "no .asl file" : files.size() + " .asl file(s) but no test action";
            out.add(DynamicTest.dynamicTest("no test actions", () -> {
                throw new AssertionError(where + " found (test actions are named test, testX..., test0... or test_...: "
                        + files.stream().map(ScriptSource::name).collect(Collectors.joining(", ")) + ")");
            }));
        }
        return out.stream();
    }

    private static DynamicTest test(ScriptSource file, ActionDefinition d, TestGoalManager.Builder setup) {
        String name = d.description() == null || d.description().isBlank() ? d.name() : d.name() + " (" + d.description() + ")";
        URI where = position(file.uri(), d.pos().line(), d.pos().column());
        List<String> needed = new ArrayList<>();
        for (Role role : d.inputs()) {
            if (!role.hasDefault()) {
                needed.add(role.name());
            }
        }
        if (!needed.isEmpty()) {
            return DynamicTest.dynamicTest(name, where, () -> {
                throw new AssertionError(file.name() + ":" + d.pos() + ": test action " + d.name()
                        + " takes inputs without defaults (" + String.join(", ", needed)
                        + "); a test action takes none but ?actor");
            });
        }
        return DynamicTest.dynamicTest(name, where, () -> {
            try (TestGoalManager gm = setup.build()) {
                if (!gm.hasLoaded(file.name())) {
                    gm.load(file);
                }
                GoalRun run = gm.run(d.name() + "(" + setup.agentName() + ")");
                GoalAssertions.assertThat(run).as(file.name() + ":" + d.pos() + " " + d.name()).succeeded();
            }
        });
    }

    private static URI position(URI file, int line, int column) {
        if (file == null || !"file".equals(file.getScheme()) || line <= 0) {
            return file;
        }
        return URI.create(file + "?line=" + line + (column > 0 ? "&column=" + column : ""));
    }

    private static String shortName(String source) {
        int slash = Math.max(source.lastIndexOf('/'), source.lastIndexOf('\\'));
        return slash < 0 ? source : source.substring(slash + 1);
    }
}
