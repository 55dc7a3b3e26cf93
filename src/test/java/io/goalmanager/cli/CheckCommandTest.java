package io.goalmanager.cli;

import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestFactory;
import org.junit.jupiter.api.io.TempDir;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.stream.Collectors;
import java.util.stream.Stream;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

/** {@code goal-manager -check -dbfile FILE}: problems with positions, exit 2 only on errors. */
class CheckCommandTest {
    private static final Path CASES = Path.of("..", "shared", "conformance", "cases");
    private static final String SYNTAX_ERROR_CASE = "c29-syntax-error.asl";

    @TempDir
    Path dir;

    /** Exit code and stdout lines of one run; stderr must stay empty for -check. */
    record Run(int code, List<String> out, String err) {
    }

    static Run check(Path... files) {
        return run(Stream.concat(Stream.of("-check"),
                Arrays.stream(files).flatMap(f -> Stream.of("-dbfile", f.toString()))).toArray(String[]::new));
    }

    static Run run(String... args) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        int code;
        try (PrintStream o = new PrintStream(out, true, StandardCharsets.UTF_8);
             PrintStream e = new PrintStream(err, true, StandardCharsets.UTF_8)) {
            code = Main.run(args, o, e);
        }
        String text = out.toString(StandardCharsets.UTF_8);
        return new Run(code, text.isEmpty() ? List.of() : List.of(text.split("\\R")), err.toString(StandardCharsets.UTF_8));
    }

    private static List<Path> cases() throws IOException {
        if (!Files.isDirectory(CASES)) {
            return List.of();
        }
        try (Stream<Path> s = Files.list(CASES)) {
            return s.filter(p -> p.toString().endsWith(".asl")).sorted().collect(Collectors.toList());
        }
    }

    @TestFactory
    Stream<DynamicTest> everyConformanceCasePassesTheCheckButTheSyntaxErrorOne() throws IOException {
        return cases().stream().map(c -> DynamicTest.dynamicTest(c.getFileName().toString(), () -> {
            Run r = check(c);
            if (c.getFileName().toString().equals(SYNTAX_ERROR_CASE)) {
                assertThat(r.code()).isEqualTo(2);
                assertThat(r.out()).anySatisfy(l -> assertThat(l).startsWith(c + ":8:"));
            } else {
                assertThat(r.code()).as("%s", r.out()).isZero();
                assertThat(r.out()).allSatisfy(l -> assertThat(l).contains(": warning: "));
            }
            assertThat(r.err()).isEmpty();
        }));
    }

    @Test
    void theSyntaxErrorCaseNamesLineEight() throws IOException {
        assumeTrue(Files.isDirectory(CASES), "no conformance cases next to this checkout");
        Run r = check(CASES.resolve(SYNTAX_ERROR_CASE));
        assertThat(r.code()).isEqualTo(2);
        assertThat(r.out()).containsExactly(CASES.resolve(SYNTAX_ERROR_CASE) + ":8:13: missing ')' after '('");
    }

    @Test
    void aCallOfAnUndefinedActionIsAWarningWithItsPosition() throws IOException {
        Path f = Files.writeString(dir.resolve("calls.asl"), "() = main() {\n  act:defined();\n  act:elsewhere(1);\n}\n"
                + "() = defined() {\n  op:sleep(1);\n}\n");
        Run r = check(f);
        assertThat(r.code()).isZero();
        assertThat(r.out()).containsExactly(f + ":3:3: warning: act:elsewhere is not defined by any loaded script"
                + " (a component may provide it)");
    }

    @Test
    void anActionDefinedInAnotherCheckedFileIsNoWarning() throws IOException {
        Path a = Files.writeString(dir.resolve("a.asl"), "() = main() {\n  act:helper();\n}\n");
        Path b = Files.writeString(dir.resolve("b.asl"), "() = helper() {\n  op:sleep(1);\n}\n");
        assertThat(check(a, b)).isEqualTo(new Run(0, List.of(), ""));
        assertThat(check(dir)).as("a directory checks every .asl in it").isEqualTo(new Run(0, List.of(), ""));
    }

    @Test
    void anUnknownOperatorIsAWarningAndAnErrorExitsTwo() throws IOException {
        Path warn = Files.writeString(dir.resolve("warn.asl"), "() = w() {\n  op:frobnicate(1);\n}\n");
        Run w = check(warn);
        assertThat(w.code()).isZero();
        assertThat(w.out()).containsExactly(warn + ":2:6: warning: unknown operator op:frobnicate (the step will fail with FAIL_NOTFOUND)");
        Path bad = Files.writeString(dir.resolve("bad.asl"), "() = b() {\n  op:sleep(1);\n  speed = 2;\n}\n");
        Run b = check(warn, bad);
        assertThat(b.code()).isEqualTo(2);
        assertThat(b.out()).contains(bad + ":3:3: unknown setting 'speed' (the settings are benefit, cost, minurg,"
                + " maxurg and timeout)");
    }

    @Test
    void strictMakesEveryWarningAnError() throws IOException {
        Path f = Files.writeString(dir.resolve("lenient.asl"), "import javax.vecmath.Point3d;\n() = w() {\n"
                + "  Point3d !p;\n  op:log(\"info\", !never);\n  op:frobnicate(1);\n}\n");
        Run lenient = check(f);
        assertThat(lenient.code()).isZero();
        assertThat(lenient.out()).hasSize(3).allSatisfy(line -> assertThat(line).contains(": warning: "));
        Run strict = run("-check", "-strict", "-dbfile", f.toString());
        assertThat(strict.code()).isEqualTo(2);
        assertThat(strict.out()).hasSize(3).allSatisfy(line -> assertThat(line).doesNotContain(": warning: ").endsWith(" [-strict]"));
        assertThat(strict.out().get(0)).startsWith(f + ":1:8: unknown class 'javax.vecmath.Point3d' in import: not on"
                + " the class path: add its jar or folder to GOAL_MANAGER_CLASSPATH");
    }

    @Test
    void aMissingFileIsAnError() {
        Run r = check(dir.resolve("missing.asl"));
        assertThat(r.code()).isEqualTo(2);
        assertThat(r.out()).containsExactly(dir.resolve("missing.asl") + ":1:1: cannot read file: no such file");
    }
}
