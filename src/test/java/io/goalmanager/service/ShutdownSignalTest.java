package io.goalmanager.service;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.IOException;
import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * The real signal path: the command line's main class in a child JVM serving HTTP, 50 goals running,
 * then SIGTERM ({@link Process#destroy()}). Every goal must end (CANCELED) with its finally block and
 * onInterrupt hook run, the log must say so, and the exit code must be 0.
 *
 * <p>The child writes to files, not pipes: {@code destroy()} also closes the pipes, and what the child
 * writes while it stops would be lost.
 */
class ShutdownSignalTest {
    private static final int GOALS = 50;
    private static final Pattern SERVING = Pattern.compile("serving the HTTP API on (http://\\S+)");

    @Test
    void sigtermDuringFiftyRunningGoalsEndsEveryOneAndExitsZero(@TempDir Path dir) throws Exception {
        Path script = ServiceFixture.script("shutdown.asl");
        Path out = dir.resolve("stdout.log");
        Path err = dir.resolve("stderr.log");
        String javaBin = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        ProcessBuilder pb = new ProcessBuilder(javaBin, "-XX:+UseSerialGC", "-XX:TieredStopAtLevel=1",
                // the jar's logging (op:log on stdout), not the quiet test configuration
                "-Dlog4j2.configurationFile=log4j2.xml",
                "-cp", System.getProperty("java.class.path"), "io.goalmanager.cli.Main",
                "-dbfile", script.toString(), "-port", "0")
                .redirectOutput(out.toFile()).redirectError(err.toFile());
        Process p = pb.start();
        try {
            String base = awaitUrl(err);
            HttpClient http = HttpClient.newBuilder().version(HttpClient.Version.HTTP_1_1).build();
            for (int i = 0; i < GOALS; i++) {
                HttpResponse<String> r = http.send(HttpRequest.newBuilder(URI.create(base + "/goals")).header("Content-Type", "application/json")
                        .POST(HttpRequest.BodyPublishers.ofString("{\"goal\": \"guarded(60000)\"}")).build(),
                        HttpResponse.BodyHandlers.ofString());
                assertThat(r.statusCode()).isEqualTo(201);
            }
            long deadline = System.currentTimeMillis() + 15_000;
            int active = 0;
            while (System.currentTimeMillis() < deadline) {
                HttpResponse<String> r = http.send(HttpRequest.newBuilder(URI.create(base + "/goals?status=ACTIVE")).build(),
                        HttpResponse.BodyHandlers.ofString());
                active = ServiceFixture.JSON.readTree(r.body()).size();
                if (active == GOALS) {
                    break;
                }
                Thread.sleep(20);
            }
            assertThat(active).as("all goals running before the signal").isEqualTo(GOALS);

            p.destroy(); // SIGTERM
            assertThat(p.waitFor(30, TimeUnit.SECONDS)).as("the process ends").isTrue();
            String log = Files.readString(err, StandardCharsets.UTF_8);
            assertThat(p.exitValue()).as(log).isZero();
            assertThat(log).contains("cancelling " + GOALS + " unfinished goals")
                    .contains("all " + GOALS + " unfinished goals ended").contains("(" + GOALS + " canceled)");
            List<String> stdout = Files.readAllLines(out, StandardCharsets.UTF_8);
            assertThat(goalsThatLogged(stdout, "finally ran")).hasSize(GOALS);
            assertThat(goalsThatLogged(stdout, "onInterrupt cancel ran")).hasSize(GOALS);
        } finally {
            p.destroyForcibly();
        }
    }

    /** The goal ids of {@code op:log} lines with this message ({@code INFO  [goal N] message}). */
    private static Set<String> goalsThatLogged(List<String> lines, String message) {
        Set<String> goals = new HashSet<>();
        Pattern line = Pattern.compile("^INFO\\s+\\[goal (\\d+)] " + Pattern.quote(message) + "$");
        for (String l : lines) {
            Matcher m = line.matcher(l);
            if (m.matches()) {
                goals.add(m.group(1));
            }
        }
        return goals;
    }

    private static String awaitUrl(Path err) throws InterruptedException, IOException {
        long deadline = System.currentTimeMillis() + 20_000;
        while (System.currentTimeMillis() < deadline) {
            Matcher m = SERVING.matcher(Files.readString(err, StandardCharsets.UTF_8));
            if (m.find()) {
                return m.group(1);
            }
            Thread.sleep(20);
        }
        throw new AssertionError("the child never said where it serves: " + Files.readString(err));
    }
}
