package io.goalmanager.service;

import com.fasterxml.jackson.databind.JsonNode;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

import java.net.http.HttpRequest;
import java.net.http.HttpResponse;

import static io.goalmanager.service.ServiceFixture.json;
import static org.assertj.core.api.Assertions.assertThat;

/** Paths and methods: the index, 404 for unknown paths, 405 with Allow, OPTIONS. */
class ApiRoutingTest {
    private static ServiceFixture f;

    @BeforeAll
    static void start() {
        f = ServiceFixture.start();
    }

    @AfterAll
    static void stop() {
        f.close();
    }

    @Test
    void indexNamesTheServiceAndItsEndpoints() {
        HttpResponse<String> r = f.get("/");
        assertThat(r.statusCode()).isEqualTo(200);
        JsonNode n = json(r);
        assertThat(n.get("service").asText()).isEqualTo("goal-manager");
        assertThat(n.get("agent").asText()).isEqualTo("self");
        assertThat(n.get("endpoints").toString()).contains("POST /goals", "GET /events", "GET /beliefs");
    }

    @Test
    void unknownPathIs404() {
        HttpResponse<String> r = f.get("/robots");
        assertThat(r.statusCode()).isEqualTo(404);
        assertThat(json(r).get("error").asText()).isEqualTo("no such path: /robots");
        assertThat(f.get("/goals/1/teleport").statusCode()).isEqualTo(404);
    }

    @Test
    void trailingSlashIsTheSamePath() {
        assertThat(f.get("/actions/").statusCode()).isEqualTo(200);
    }

    @Test
    void wrongMethodIs405WithAllow() {
        HttpResponse<String> r = f.send(f.request("/goals").DELETE());
        assertThat(r.statusCode()).isEqualTo(405);
        assertThat(r.headers().firstValue("Allow")).contains("GET, POST, OPTIONS");
        assertThat(json(r).get("error").asText()).contains("DELETE is not allowed on /goals");
        HttpResponse<String> g = f.post("/goals/1", "{}");
        assertThat(g.statusCode()).isEqualTo(405);
        assertThat(g.headers().firstValue("Allow")).contains("GET, OPTIONS");
        assertThat(f.get("/goals/1/cancel").statusCode()).isEqualTo(405);
        assertThat(f.post("/actions", "").statusCode()).isEqualTo(405);
    }

    @Test
    void optionsListsTheMethods() {
        HttpResponse<String> r = f.send(f.request("/beliefs").method("OPTIONS", HttpRequest.BodyPublishers.noBody()));
        assertThat(r.statusCode()).isEqualTo(204);
        assertThat(r.headers().firstValue("Allow")).contains("GET, POST, OPTIONS");
    }

    @Test
    void boundToLoopbackByDefault() {
        assertThat(f.service.getAddress().getAddress().isLoopbackAddress()).isTrue();
        assertThat(f.service.getUrl()).startsWith("http://127.0.0.1:");
    }
}
