package io.goalmanager.cli;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * A real heap exhaustion, in a child JVM with {@code -Xmx64m}: the goal that allocates without bound
 * fails with {@code error("java.lang.OutOfMemoryError","Java heap space")}, its memory is released (the
 * next goal allocates about 20 MB), cancel still works, and {@code -once} prints the GOAL line and
 * exits 1 instead of hanging.
 */
class OutOfMemoryTest {
    private static final String OOM = "error(\"java.lang.OutOfMemoryError\",\"Java heap space\")";

    private static Path script() throws Exception {
        return Path.of(OutOfMemoryTest.class.getResource("/asl/goal/oom.asl").toURI());
    }

    private static Process start(Path dir, String mainClass, String... args) throws Exception {
        String javaBin = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        List<String> cmd = new ArrayList<>(List.of(javaBin, "-Xmx64m", "-XX:+UseSerialGC", "-XX:TieredStopAtLevel=1",
                "-cp", System.getProperty("java.class.path"), mainClass));
        cmd.addAll(List.of(args));
        return new ProcessBuilder(cmd).redirectOutput(dir.resolve("stdout.log").toFile())
                .redirectError(dir.resolve("stderr.log").toFile()).start();
    }

    private static String read(Path f) throws Exception {
        return Files.readString(f, StandardCharsets.UTF_8);
    }

    @Test
    void aGoalThatExhaustsTheHeapFailsAndTheNextGoalsRun(@TempDir Path dir) throws Exception {
        Process p = start(dir, OutOfMemoryChild.class.getName(), script().toString());
        try {
            boolean ended = p.waitFor(120, TimeUnit.SECONDS);
            String out = read(dir.resolve("stdout.log"));
            String err = read(dir.resolve("stderr.log"));
            assertThat(ended).as("the child ends; stdout:%n%s%nstderr:%n%s", out, err).isTrue();
            assertThat(p.exitValue()).as(err).isZero();
            assertThat(out.lines().filter(l -> l.startsWith("RESULT ")).toList()).as(err).containsExactly(
                    "RESULT grow() FAILED FAIL " + OOM,
                    "RESULT fillTo(1000000) SUCCEEDED SUCCESS null",
                    "RESULT growViaArgument() FAILED FAIL " + OOM,
                    "RESULT fillTo(1000000) SUCCEEDED SUCCESS null",
                    "RESULT quick() SUCCEEDED SUCCESS null",
                    "RESULT busy() CANCELED CANCEL null");
            assertThat(err).contains("java.lang.OutOfMemoryError").doesNotContain("Exception in thread");
        } finally {
            p.destroyForcibly();
        }
    }

    @Test
    void onceWithAGoalThatExhaustsTheHeapPrintsItsGoalLineAndExitsOne(@TempDir Path dir) throws Exception {
        Process p = start(dir, Main.class.getName(), "-once", "-dbfile", script().toString(),
                "-goal", "grow()", "-goal", "quick()");
        try {
            boolean ended = p.waitFor(120, TimeUnit.SECONDS);
            String out = read(dir.resolve("stdout.log"));
            String err = read(dir.resolve("stderr.log"));
            assertThat(ended).as("-once ends; stdout:%n%s%nstderr:%n%s", out, err).isTrue();
            assertThat(p.exitValue()).as(err).isEqualTo(1);
            assertThat(out.lines().filter(l -> l.startsWith("GOAL ")).toList()).as(err)
                    .containsExactly("GOAL 1 FAILED FAIL grow() " + OOM, "GOAL 2 SUCCEEDED SUCCESS quick()");
        } finally {
            p.destroyForcibly();
        }
    }
}
