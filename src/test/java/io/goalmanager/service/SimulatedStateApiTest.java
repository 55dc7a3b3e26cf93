package io.goalmanager.service;

import com.fasterxml.jackson.databind.JsonNode;
import io.goalmanager.state.StateMachine;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

import java.lang.ref.WeakReference;
import java.net.http.HttpResponse;
import java.util.ArrayList;
import java.util.List;

import static io.goalmanager.service.ServiceFixture.json;
import static org.assertj.core.api.Assertions.assertThat;

/**
 * {@code GET /goals/{id}} of a SIMULATE goal whose simulated state was released (docs/service.md):
 * {@code simulatedStateForgotten} instead of {@code simulatedFacts}, every other field as before.
 */
class SimulatedStateApiTest {
    private static ServiceFixture f;

    @BeforeAll
    static void start() {
        f = ServiceFixture.start(c -> { }, g -> g.simulatedStateRetention(1));
    }

    @AfterAll
    static void stop() {
        f.close();
    }

    private static long simulate(String goal) {
        HttpResponse<String> r = f.post("/goals?wait=10000", "{\"goal\": \"" + goal + "\", \"type\": \"SIMULATE\"}");
        assertThat(r.statusCode()).as(r.body()).isEqualTo(201);
        JsonNode g = json(r);
        assertThat(g.get("status").asText()).as(r.body()).isEqualTo("SUCCEEDED");
        return g.get("id").asLong();
    }

    private static List<String> facts(JsonNode g) {
        List<String> out = new ArrayList<>();
        g.get("simulatedFacts").forEach(n -> out.add(n.asText()));
        return out;
    }

    @Test
    void anOlderSimulatedGoalSaysItsStateWasForgottenAndKeepsEverythingElse() throws InterruptedException {
        long first = simulate("at(self,garden)");
        JsonNode kept = f.awaitGoal(first);
        assertThat(facts(kept)).contains("at(self,garden)");
        assertThat(kept.has("simulatedStateForgotten")).isFalse();
        WeakReference<StateMachine> copy = new WeakReference<>(f.gm.getGoal(first).getState());

        long second = simulate("at(self,kitchen)");
        // answered requests, waiters and the event hub keep nothing of it either
        for (int i = 0; i < 20 && copy.get() != null; i++) {
            System.gc();
            Thread.sleep(50);
        }
        assertThat(copy.get()).as("the released copy is collected").isNull();

        JsonNode g = f.awaitGoal(first);
        assertThat(g.has("simulatedFacts")).as(g.toString()).isFalse();
        assertThat(g.has("simulatedFactsOmitted")).isFalse();
        assertThat(g.get("simulatedStateForgotten").asBoolean()).as(g.toString()).isTrue();
        assertThat(g.get("id").asLong()).isEqualTo(first);
        assertThat(g.get("type").asText()).isEqualTo("SIMULATE");
        assertThat(g.get("status").asText()).isEqualTo("SUCCEEDED");
        assertThat(g.get("actionStatus").asText()).isEqualTo("SUCCESS");
        assertThat(g.get("ended").asLong()).isPositive();

        // the context tree is still there
        JsonNode ctx = json(f.get("/goals/" + first + "/context"));
        assertThat(ctx.get("goalStatus").asText()).isEqualTo("SUCCEEDED");
        assertThat(ctx.toString()).contains("goTo(self,garden)");

        // the newest keeps its facts; an ACT goal's answer is unchanged
        JsonNode newest = f.awaitGoal(second);
        assertThat(facts(newest)).contains("at(self,kitchen)");
        assertThat(newest.has("simulatedStateForgotten")).isFalse();
        JsonNode act = f.awaitGoal(f.submit("quick()"));
        assertThat(act.has("simulatedStateForgotten")).isFalse();
        assertThat(act.has("simulatedFacts")).isFalse();
    }
}
