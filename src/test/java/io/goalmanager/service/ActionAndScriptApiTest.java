package io.goalmanager.service;

import com.fasterxml.jackson.databind.JsonNode;
import org.junit.jupiter.api.Test;

import java.net.http.HttpResponse;

import static io.goalmanager.service.ServiceFixture.json;
import static org.assertj.core.api.Assertions.assertThat;

/** {@code GET /actions} and {@code POST /scripts} (403 without -allowscripts). */
class ActionAndScriptApiTest {

    @Test
    void actionsListEveryEntryWithItsSignatureRolesConditionsEffectsAndSource() {
        try (ServiceFixture f = ServiceFixture.start()) {
            HttpResponse<String> r = f.get("/actions");
            assertThat(r.statusCode()).isEqualTo(200);
            JsonNode goTo = null;
            JsonNode sleepy = null;
            for (JsonNode a : json(r)) {
                assertThat(a.has("name") && a.has("signature") && a.has("roles") && a.has("conditions")
                        && a.has("effects") && a.has("source")).as(a.toString()).isTrue();
                if (a.get("name").asText().equals("goTo")) {
                    goTo = a;
                }
                if (a.get("name").asText().equals("sleepy")) {
                    sleepy = a;
                }
            }
            assertThat(goTo).isNotNull();
            assertThat(goTo.get("signature").asText()).isEqualTo("goTo(?actor,?to)");
            assertThat(goTo.get("source").asText()).endsWith("service.asl");
            assertThat(goTo.get("effects").get(0).get("type").asText()).isEqualTo("SUCCESS");
            assertThat(goTo.get("effects").get(0).get("predicate").asText()).isEqualTo("at(?actor,?to)");
            assertThat(sleepy.get("roles").get(0).get("name").asText()).isEqualTo("?ms");
            assertThat(sleepy.get("roles").get(0).get("type").asText()).isEqualTo("long");
            assertThat(sleepy.get("roles").get(0).get("direction").asText()).isEqualTo("input");
            assertThat(json(f.get("/actions?name=goTo")).size()).isEqualTo(1);
        }
    }

    @Test
    void scriptsAreForbiddenWithoutAllowScripts() {
        try (ServiceFixture f = ServiceFixture.start()) {
            HttpResponse<String> r = f.postAsl("/scripts", "() = hello() { !x = op:+(1, 1); }");
            assertThat(r.statusCode()).isEqualTo(403);
            assertThat(json(r).get("error").asText()).contains("-allowscripts");
            assertThat(f.gm.getActionDatabase().hasName("hello")).isFalse();
        }
    }

    @Test
    void aLoadedScriptCanBeRunAtOnce() {
        try (ServiceFixture f = ServiceFixture.start(c -> c.allowScripts(true))) {
            HttpResponse<String> r = f.postAsl("/scripts?source=greet.asl",
                    "() = hello() { !x = op:+(1, 1); }\n() = bye() { !y = op:+(2, 2); }\n");
            assertThat(r.statusCode()).as(r.body()).isEqualTo(200);
            assertThat(json(r).get("loaded").toString()).isEqualTo("[\"hello\",\"bye\"]");
            assertThat(json(r).get("source").asText()).isEqualTo("greet.asl");
            assertThat(f.awaitGoal(f.submit("hello()")).get("status").asText()).isEqualTo("SUCCEEDED");
            // the same source again replaces what it loaded
            HttpResponse<String> again = f.postAsl("/scripts?source=greet.asl", "() = hello() { !x = op:+(1, 1); }\n");
            assertThat(again.statusCode()).isEqualTo(200);
            assertThat(f.gm.getActionDatabase().hasName("bye")).isFalse();
        }
    }

    @Test
    void aScriptWithErrorsLoadsNothingAndSaysWhere() {
        try (ServiceFixture f = ServiceFixture.start(c -> c.allowScripts(true))) {
            HttpResponse<String> r = f.postAsl("/scripts", "() = fine() { !x = op:+(1, 1); }\n() = bad( {\n}\n");
            assertThat(r.statusCode()).isEqualTo(400);
            JsonNode e = json(r).get("errors").get(0);
            assertThat(e.get("line").asInt()).isEqualTo(2);
            assertThat(e.get("column").asInt()).isPositive();
            assertThat(e.get("message").asText()).isNotBlank();
            assertThat(f.gm.getActionDatabase().hasName("fine")).isFalse();
        }
    }
}
