package io.goalmanager.service;

import com.fasterxml.jackson.databind.JsonNode;
import io.goalmanager.belief.PrologBelief;
import io.goalmanager.belief.PrologLimits;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

import java.net.URLEncoder;
import java.net.http.HttpResponse;
import java.nio.charset.StandardCharsets;

import static io.goalmanager.service.ServiceFixture.json;
import static org.assertj.core.api.Assertions.assertThat;

/** {@code /beliefs}: queries with bindings, assert and retract, and their errors. */
class BeliefApiTest {
    private static ServiceFixture f;

    @BeforeAll
    static void start() {
        f = ServiceFixture.start();
    }

    @AfterAll
    static void stop() {
        f.close();
    }

    @BeforeEach
    void clean() {
        f.gm.getStateMachine().retractFact("at(X,Y)");
        f.gm.getStateMachine().retractFact("holding(X)");
    }

    private static HttpResponse<String> query(String q) {
        return f.get("/beliefs?query=" + URLEncoder.encode(q, StandardCharsets.UTF_8));
    }

    @Test
    void queryGivesOneBindingObjectPerSolutionWithTheNamesAsWritten() {
        assertThat(f.post("/beliefs", "{\"assert\": \"at(self,kitchen)\"}").statusCode()).isEqualTo(200);
        HttpResponse<String> r = query("at(X,Y)");
        assertThat(r.statusCode()).isEqualTo(200);
        assertThat(r.body()).isEqualTo("[{\"X\":\"self\",\"Y\":\"kitchen\"}]");
        assertThat(query("at(?who,kitchen)").body()).isEqualTo("[{\"who\":\"self\"}]");
    }

    @Test
    void groundQueryGivesOneEmptyBindingWhenItHoldsAndNoneWhenNot() {
        f.post("/beliefs", "{\"assert\": \"at(self,kitchen)\"}");
        assertThat(query("at(self,kitchen)").body()).isEqualTo("[{}]");
        assertThat(query("at(self,garden)").body()).isEqualTo("[]");
    }

    @Test
    void assertAndRetractChangeTheState() {
        HttpResponse<String> a = f.post("/beliefs", "{\"assert\": [\"holding(mug)\", \"holding(cup)\"]}");
        assertThat(json(a).get("changed").asBoolean()).isTrue();
        assertThat(json(query("holding(X)")).size()).isEqualTo(2);
        assertThat(json(f.post("/beliefs", "{\"assert\": \"holding(mug)\"}")).get("changed").asBoolean()).isFalse();
        HttpResponse<String> r = f.post("/beliefs", "{\"retract\": \"holding(mug)\"}");
        assertThat(r.statusCode()).isEqualTo(200);
        assertThat(json(r).get("changed").asBoolean()).isTrue();
        assertThat(query("holding(X)").body()).isEqualTo("[{\"X\":\"cup\"}]");
        assertThat(f.gm.getStateMachine().getHistory().get(f.gm.getStateMachine().getHistory().size() - 1)
                .getCause().getSource()).isEqualTo("http");
    }

    @Test
    void factsListsWhatTheBeliefHolds() {
        f.post("/beliefs", "{\"assert\": \"holding(spoon)\"}");
        JsonNode facts = json(f.get("/beliefs/facts"));
        assertThat(facts.toString()).contains("\"holding(spoon)\"");
    }

    @Test
    void aListingIsBoundedLikeAQuery() {
        PrologBelief belief = (PrologBelief) f.gm.getStateMachine().getBelief();
        PrologLimits before = belief.getLimits();
        belief.setLimits(before.withMaxSolutions(20));
        try {
            for (int i = belief.size(); i < 20; i++) {
                f.gm.getStateMachine().assertFact("cell(c" + i + ")");
            }
            assertThat(json(f.get("/beliefs/facts")).size()).isEqualTo(20);
            f.gm.getStateMachine().assertFact("cell(one_more)");
            HttpResponse<String> r = f.get("/beliefs/facts");
            assertThat(r.statusCode()).isEqualTo(400);
            assertThat(json(r).get("error").asText()).isEqualTo("the belief holds 21 facts, more than a listing gives"
                    + " (20): ask for some with /beliefs?query=, e.g. /beliefs?query=at(X,Y)");
            assertThat(query("cell(X)").statusCode()).isEqualTo(400); // and so is a query for all of them
        } finally {
            f.gm.getStateMachine().retractFact("cell(X)");
            belief.setLimits(before);
        }
    }

    @Test
    void badBeliefRequestsAre400() {
        HttpResponse<String> p = query("at(self");
        assertThat(p.statusCode()).isEqualTo(400);
        assertThat(json(p).get("error").asText()).contains("at column 8");
        assertThat(f.get("/beliefs").statusCode()).isEqualTo(400);
        assertThat(json(f.post("/beliefs", "{\"assert\": \"p(X)\"}")).get("error").asText()).contains("has variables");
        assertThat(json(f.post("/beliefs", "{\"assert\": \"p(a)\", \"retract\": \"q(a)\"}")).get("error").asText())
                .contains("exactly one");
        assertThat(json(f.post("/beliefs", "{}")).get("error").asText()).contains("exactly one");
        assertThat(json(f.post("/beliefs", "{\"assert\": 3}")).get("error").asText()).contains("must be a string");
        assertThat(json(f.post("/beliefs", "{\"assert\": [\"p(a)\", 3]}")).get("error").asText()).contains("[1]");
        assertThat(json(f.post("/beliefs", "{\"forget\": \"p(a)\"}")).get("error").asText()).contains("unknown field");
        assertThat(json(f.post("/beliefs", "{\"assert\": [\"p(a)\", \"q(\"]}")).get("error").asText()).contains("column");
        assertThat(f.gm.getStateMachine().holds("p(a)")).isFalse();
    }
}
