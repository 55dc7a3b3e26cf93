package io.goalmanager.remote;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * The two-process example of {@code docs/remote.md}, as written there: the Goal Manager's command
 * line in one JVM, the demo robot attached with {@code RemoteComponent}'s command line in another,
 * and the goal posted over HTTP. Only the ports differ (free ones instead of 8080 and 50051), and
 * {@code bin/goal-manager} / {@code target/goal-manager.jar} are the test's class path.
 */
class RemoteExampleTest {
    private static final Pattern HTTP = Pattern.compile("serving the HTTP API on (http://\\S+)");
    private static final Pattern GRPC = Pattern.compile("serving remote components \\(gRPC\\) on (\\S+)");

    @TempDir
    Path dir;

    @Test
    void theTwoProcessExampleOfTheDocsRuns() throws Exception {
        List<String> block = exampleBlock();
        String gmLine = line(block, "bin/goal-manager ");
        String componentLine = line(block, "java -cp target/goal-manager.jar io.goalmanager.remote.RemoteComponent ");
        String curlLine = line(block, "curl ");

        List<String> gmArgs = new ArrayList<>(words(gmLine.substring("bin/goal-manager ".length())));
        replace(gmArgs, "-port", "8080", "0");
        replace(gmArgs, "-grpcport", "50051", "0");
        List<String> cmd = new ArrayList<>(List.of(ComponentProcess.java(), "-XX:+UseSerialGC", "-XX:TieredStopAtLevel=1",
                "-cp", System.getProperty("java.class.path"), "io.goalmanager.cli.Main"));
        cmd.addAll(gmArgs);
        Path err = dir.resolve("gm.err");
        Process gm = new ProcessBuilder(cmd).redirectOutput(dir.resolve("gm.out").toFile()).redirectError(err.toFile()).start();
        try {
            String base = await(err, HTTP);
            String grpc = await(err, GRPC);
            assertThat(grpc).startsWith("127.0.0.1:");

            List<String> c = words(componentLine.substring(componentLine.indexOf("RemoteComponent ") + "RemoteComponent ".length()));
            assertThat(c.get(c.size() - 2)).isEqualTo("localhost:50051");
            String target = "localhost:" + grpc.substring(grpc.indexOf(':') + 1);
            try (ComponentProcess robot = ComponentProcess.start(dir, target, c.get(c.size() - 1),
                    c.subList(0, c.size() - 2).toArray(new String[0]))) {
                robot.awaitAttached(1, 60_000);
                assertThat(robot.errors()).contains("remote-component: attached io.goalmanager.demo.DemoRobot (4 actions) to "
                        + target);

                Matcher url = Pattern.compile("'localhost:8080(/[^']*)'").matcher(curlLine);
                Matcher body = Pattern.compile("--json '([^']*)'").matcher(curlLine);
                assertThat(url.find() && body.find()).as(curlLine).isTrue();
                HttpResponse<String> r = HttpClient.newHttpClient().send(HttpRequest.newBuilder(URI.create(base + url.group(1)))
                        .timeout(Duration.ofSeconds(60)).header("Content-Type", "application/json").POST(HttpRequest.BodyPublishers.ofString(body.group(1))).build(),
                        HttpResponse.BodyHandlers.ofString());
                assertThat(r.statusCode()).as(r.body()).isEqualTo(201);
                JsonNode goal = new ObjectMapper().readTree(r.body());
                assertThat(goal.get("status").asText()).as(r.body()).isEqualTo("SUCCEEDED");
                // the driver's methods ran in the driver's process
                robot.awaitOutput("drives from the hallway into the livingroom", 1, 10_000);
            }
        } finally {
            gm.destroy();
            if (!gm.waitFor(20, TimeUnit.SECONDS)) {
                gm.destroyForcibly();
            }
        }
        assertThat(gm.exitValue()).as(Files.readString(err)).isZero();
    }

    /** The shell block after the example marker of docs/remote.md, without comment lines. */
    private static List<String> exampleBlock() throws Exception {
        List<String> lines = Files.readAllLines(Path.of("docs/remote.md"), StandardCharsets.UTF_8);
        int i = 0;
        while (!lines.get(i).startsWith("<!-- example: two processes")) {
            i++;
        }
        assertThat(lines.get(++i)).isEqualTo("```sh");
        List<String> out = new ArrayList<>();
        for (i++; !lines.get(i).startsWith("```"); i++) {
            if (!lines.get(i).isBlank() && !lines.get(i).startsWith("#")) {
                out.add(lines.get(i));
            }
        }
        return out;
    }

    private static String line(List<String> block, String prefix) {
        return block.stream().filter(l -> l.startsWith(prefix)).findFirst()
                .orElseThrow(() -> new AssertionError("no line " + prefix + " in " + block));
    }

    private static List<String> words(String s) {
        return new ArrayList<>(Arrays.asList(s.trim().split("\\s+")));
    }

    private static void replace(List<String> args, String flag, String from, String to) {
        int i = args.indexOf(flag);
        assertThat(i).as(flag + " in " + args).isGreaterThanOrEqualTo(0);
        assertThat(args.get(i + 1)).isEqualTo(from);
        args.set(i + 1, to);
    }

    private static String await(Path err, Pattern p) throws Exception {
        long deadline = System.currentTimeMillis() + 60_000;
        while (System.currentTimeMillis() < deadline) {
            Matcher m = p.matcher(Files.readString(err, StandardCharsets.UTF_8));
            if (m.find()) {
                return m.group(1);
            }
            Thread.sleep(20);
        }
        throw new AssertionError("the Goal Manager never said " + p + ": " + Files.readString(err));
    }
}
