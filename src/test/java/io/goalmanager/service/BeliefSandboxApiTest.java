package io.goalmanager.service;

import com.fasterxml.jackson.databind.JsonNode;
import io.goalmanager.belief.PrologBelief;
import io.goalmanager.belief.PrologLimits;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

import java.net.URLEncoder;
import java.net.http.HttpResponse;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.time.Duration;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;

import static io.goalmanager.service.ServiceFixture.json;
import static org.assertj.core.api.Assertions.assertThat;

/**
 * The findings of the hostile-input review, over HTTP: a query cannot load tuProlog's Java library
 * or create a file, {@code halt} as a query or a goal stops nothing, and an endless query holds up
 * no write and no other query.
 */
@Timeout(value = 120, unit = TimeUnit.SECONDS)
class BeliefSandboxApiTest {
    @TempDir
    Path dir;
    private ServiceFixture f;

    @BeforeEach
    void start() {
        f = ServiceFixture.start();
    }

    @AfterEach
    void stop() {
        f.close();
    }

    private HttpResponse<String> query(String q) {
        return f.get("/beliefs?query=" + URLEncoder.encode(q, StandardCharsets.UTF_8));
    }

    @Test
    void aQueryCannotLoadJavaNorCreateAFile() {
        Path canary = dir.resolve("created-by-a-query");
        HttpResponse<String> load = query("forall(text_term(\"load_library('alice.tuprolog.lib.OOLibrary')\",G),call(G))");
        assertThat(load.statusCode()).isEqualTo(400);
        assertThat(json(load).get("error").asText()).contains("load_library/1 is not available in the belief");
        HttpResponse<String> create = query("','(java_object('java.io.File', '.'('" + canary + "', '[]'), F),"
                + " java_call(F, createNewFile, R))");
        assertThat(create.statusCode()).isEqualTo(200);
        assertThat(create.body()).isEqualTo("[]");
        assertThat(canary).doesNotExist();
        HttpResponse<String> sneak = query("call(assertz(at(self,moon)))");
        assertThat(sneak.statusCode()).isEqualTo(400);
        assertThat(query("at(self,moon)").body()).isEqualTo("[]");
    }

    @Test
    void haltAsAQueryOrAGoalStopsNothing() {
        HttpResponse<String> q = query("halt");
        assertThat(q.statusCode()).isEqualTo(400);
        assertThat(json(q).get("error").asText()).startsWith("query halt(): ").contains("halt/0 is not available in the belief");
        long id = f.submit("halt");
        JsonNode g = f.awaitGoal(id);
        assertThat(g.get("status").asText()).isEqualTo("FAILED");
        assertThat(g.get("failCondition").asText()).contains("halt/0 is not available in the belief");
        assertThat(f.get("/").statusCode()).isEqualTo(200);
        assertThat(f.post("/beliefs", "{\"assert\": \"at(self,kitchen)\"}").statusCode()).isEqualTo(200);
    }

    @Test
    void anEndlessQueryHoldsUpNoWriteAndNoOtherQuery() throws Exception {
        PrologBelief belief = (PrologBelief) f.gm.getStateMachine().getBelief();
        belief.setLimits(PrologLimits.DEFAULT.withTimeoutMillis(10_000).withMaxInferences(Long.MAX_VALUE));
        assertThat(query("','(true, true)").statusCode()).isEqualTo(200); // an engine, idle
        CompletableFuture<HttpResponse<String>> endless = f.http.sendAsync(
                f.request("/beliefs?query=" + URLEncoder.encode("forall(repeat,true)", StandardCharsets.UTF_8))
                        .timeout(Duration.ofSeconds(60)).GET().build(), HttpResponse.BodyHandlers.ofString());
        long until = System.nanoTime() + TimeUnit.SECONDS.toNanos(30);
        while (!belief.engineInfo().isEmpty() && System.nanoTime() < until) {
            Thread.sleep(5);
        }
        assertThat(belief.engineInfo()).as("the endless query holds the engine").isEmpty();

        long t0 = System.nanoTime();
        assertThat(f.post("/beliefs", "{\"assert\": \"at(mug,kitchen)\"}").statusCode()).isEqualTo(200);
        assertThat(query("at(X,kitchen)").body()).isEqualTo("[{\"X\":\"mug\"}]");
        assertThat(f.post("/beliefs", "{\"retract\": \"at(mug,kitchen)\"}").statusCode()).isEqualTo(200);
        assertThat((System.nanoTime() - t0) / 1_000_000).as("writes and a query next to the endless one, ms")
                .isLessThan(4_000);
        assertThat(query("findall(X, at(X,kitchen), L)").statusCode()).as("a second engine").isEqualTo(200);
        assertThat(endless).isNotDone();

        HttpResponse<String> r = endless.get(60, TimeUnit.SECONDS);
        assertThat(r.statusCode()).isEqualTo(400);
        assertThat(json(r).get("error").asText()).endsWith("query forall(repeat,true) exceeded 10000 ms");
    }
}
