package io.goalmanager.service;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import io.goalmanager.GoalManagerImpl;

import java.io.IOException;
import java.net.URI;
import java.net.URISyntaxException;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.file.Path;
import java.time.Duration;
import java.util.function.Consumer;

/**
 * A Goal Manager with the test scripts of {@code asl/service/} and the real HTTP service on an
 * ephemeral loopback port, plus a {@link HttpClient} to talk to it.
 */
final class ServiceFixture implements AutoCloseable {
    static final ObjectMapper JSON = new ObjectMapper();

    final GoalManagerImpl gm;
    final AgentService service;
    final HttpClient http;
    final String base;

    private ServiceFixture(GoalManagerImpl gm, AgentService service) {
        this.gm = gm;
        this.service = service;
        this.http = HttpClient.newBuilder().version(HttpClient.Version.HTTP_1_1)
                .connectTimeout(Duration.ofSeconds(5)).build();
        this.base = service.getUrl();
    }

    static ServiceFixture start() {
        return start(c -> { });
    }

    /** Starts with the defaults (access log off) changed by {@code tweak}. */
    static ServiceFixture start(Consumer<ServiceConfig.Builder> tweak) {
        return start(tweak, g -> { });
    }

    /** Starts with the service's defaults changed by {@code tweak} and the Goal Manager's by {@code gmTweak}. */
    static ServiceFixture start(Consumer<ServiceConfig.Builder> tweak, Consumer<GoalManagerImpl.Builder> gmTweak) {
        GoalManagerImpl.Builder gb = GoalManagerImpl.builder().dbFile(script("service.asl"));
        gmTweak.accept(gb);
        GoalManagerImpl gm = gb.build();
        ServiceConfig.Builder b = ServiceConfig.builder().port(0).accessLog(false);
        tweak.accept(b);
        try {
            return new ServiceFixture(gm, AgentService.start(gm, b.build()));
        } catch (IOException | RuntimeException e) {
            gm.close();
            throw new IllegalStateException(e);
        }
    }

    static Path script(String name) {
        try {
            return Path.of(ServiceFixture.class.getResource("/asl/service/" + name).toURI());
        } catch (URISyntaxException e) {
            throw new IllegalStateException(e);
        }
    }

    URI uri(String path) {
        return URI.create(base + path);
    }

    HttpRequest.Builder request(String path) {
        return HttpRequest.newBuilder(uri(path)).timeout(Duration.ofSeconds(30));
    }

    HttpResponse<String> get(String path) {
        return send(request(path).GET());
    }

    /** POSTs a JSON body ({@code Content-Type: application/json}; the service refuses bodies of other types). */
    HttpResponse<String> post(String path, String body) {
        return send(request(path).header("Content-Type", "application/json")
                .POST(HttpRequest.BodyPublishers.ofString(body)));
    }

    /** POSTs ASL text ({@code Content-Type: text/x-asl}), as {@code POST /scripts} takes it. */
    HttpResponse<String> postAsl(String path, String asl) {
        return send(request(path).header("Content-Type", "text/x-asl; charset=utf-8")
                .POST(HttpRequest.BodyPublishers.ofString(asl)));
    }

    HttpResponse<String> send(HttpRequest.Builder r) {
        try {
            return http.send(r.build(), HttpResponse.BodyHandlers.ofString());
        } catch (IOException e) {
            throw new IllegalStateException(e);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException(e);
        }
    }

    static JsonNode json(HttpResponse<String> r) {
        try {
            return JSON.readTree(r.body());
        } catch (IOException e) {
            throw new IllegalStateException("not JSON: " + r.body(), e);
        }
    }

    /** Submits a goal; returns its id. */
    long submit(String goal) {
        HttpResponse<String> r = post("/goals", "{\"goal\": \"" + goal + "\"}");
        if (r.statusCode() != 201) {
            throw new IllegalStateException("submit " + goal + ": " + r.statusCode() + " " + r.body());
        }
        return json(r).get("id").asLong();
    }

    /** The goal once terminal (long poll up to 10 s). */
    JsonNode awaitGoal(long id) {
        return json(get("/goals/" + id + "?wait=10000"));
    }

    @Override
    public void close() {
        service.close();
        gm.close();
    }
}
