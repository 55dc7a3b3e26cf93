package io.goalmanager.cli;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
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
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * The first example of {@code docs/service.md}, as a reader runs it: its {@code bin/goal-manager} line
 * (on port 0 instead of 8080) in a child JVM from the project's root, then its {@code curl} lines.
 */
class ServiceDocExampleTest {
    private static final Pattern SERVING = Pattern.compile("serving the HTTP API on (http://\\S+)");
    private static final Pattern POST = Pattern.compile("curl -s --json '([^']*)' localhost:8080(\\S+)");
    private static final Pattern GET = Pattern.compile("curl -s '?localhost:8080([^' ]+)'?");

    @Test
    void theQuickStartOfTheServicePageReachesTheKitchen(@TempDir Path dir) throws Exception {
        List<String> block = firstShellBlock(Files.readAllLines(Path.of("docs/service.md"), StandardCharsets.UTF_8));
        String start = block.stream().filter(l -> l.startsWith("bin/goal-manager ")).findFirst().orElseThrow();
        assertThat(start).contains("-port 8080");
        List<String> cmd = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-XX:TieredStopAtLevel=1", "-cp", System.getProperty("java.class.path"), Main.class.getName()));
        cmd.addAll(Arrays.asList(start.substring("bin/goal-manager ".length()).replace("-port 8080", "-port 0").split(" +")));
        Path err = dir.resolve("stderr.log");
        Process p = new ProcessBuilder(cmd).redirectOutput(dir.resolve("stdout.log").toFile()).redirectError(err.toFile()).start();
        try {
            String base = awaitUrl(err);
            HttpClient http = HttpClient.newBuilder().version(HttpClient.Version.HTTP_1_1).build();
            ObjectMapper json = new ObjectMapper();
            List<JsonNode> answers = new ArrayList<>();
            for (String line : block) {
                Matcher post = POST.matcher(line);
                Matcher get = GET.matcher(line);
                HttpRequest.Builder rq;
                if (post.find()) {
                    rq = HttpRequest.newBuilder(URI.create(base + post.group(2))).header("Content-Type", "application/json")
                            .POST(HttpRequest.BodyPublishers.ofString(post.group(1)));
                } else if (get.find()) {
                    rq = HttpRequest.newBuilder(URI.create(base + get.group(1)));
                } else {
                    continue;
                }
                HttpResponse<String> r = http.send(rq.build(), HttpResponse.BodyHandlers.ofString());
                assertThat(r.statusCode()).as(line + " -> " + r.body()).isBetween(200, 201);
                answers.add(json.readTree(r.body()));
            }
            assertThat(answers).hasSize(2);
            assertThat(answers.get(0).get("id").asLong()).isEqualTo(1);
            assertThat(answers.get(1).get("status").asText()).as(answers.get(1).toString()).isEqualTo("SUCCEEDED");
        } finally {
            p.destroy();
            p.waitFor(20, TimeUnit.SECONDS);
            p.destroyForcibly();
        }
    }

    private static List<String> firstShellBlock(List<String> lines) {
        int from = lines.indexOf("```sh");
        assertThat(from).as("a ```sh block").isNotNegative();
        int to = lines.subList(from + 1, lines.size()).indexOf("```") + from + 1;
        return lines.subList(from + 1, to);
    }

    private static String awaitUrl(Path err) throws InterruptedException, IOException {
        long deadline = System.currentTimeMillis() + 30_000;
        while (System.currentTimeMillis() < deadline) {
            Matcher m = SERVING.matcher(Files.readString(err, StandardCharsets.UTF_8));
            if (m.find()) {
                return m.group(1);
            }
            Thread.sleep(20);
        }
        throw new AssertionError("the service never said where it serves: " + Files.readString(err));
    }
}
