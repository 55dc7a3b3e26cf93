package io.goalmanager.service;

import com.fasterxml.jackson.databind.JsonNode;
import org.junit.jupiter.api.Test;

import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.time.Duration;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;

import static org.assertj.core.api.Assertions.assertThat;

/** 200 clients at once, each with its own connection, submitting goals and polling them. */
class ConcurrentClientsTest {
    private static final int CLIENTS = 200;

    @Test
    void twoHundredClientsSubmitAndPollConcurrently() throws Exception {
        try (ServiceFixture f = ServiceFixture.start()) {
            ExecutorService threads = Executors.newFixedThreadPool(CLIENTS);
            CountDownLatch go = new CountDownLatch(1);
            List<Future<long[]>> results = new ArrayList<>();
            try {
                for (int c = 0; c < CLIENTS; c++) {
                    int client = c;
                    results.add(threads.submit(() -> {
                        HttpClient http = HttpClient.newBuilder().version(HttpClient.Version.HTTP_1_1)
                                .connectTimeout(Duration.ofSeconds(10)).build();
                        go.await();
                        long[] ids = new long[3];
                        for (int i = 0; i < ids.length; i++) {
                            String goal = switch ((client + i) % 3) {
                                case 0 -> "quick()";
                                case 1 -> "sleepy(20)";
                                default -> "at(self,room" + client + ")";
                            };
                            HttpResponse<String> s = http.send(HttpRequest.newBuilder(f.uri("/goals")).header("Content-Type", "application/json")
                                    .POST(HttpRequest.BodyPublishers.ofString("{\"goal\": \"" + goal + "\"}")).build(),
                                    HttpResponse.BodyHandlers.ofString());
                            assertThat(s.statusCode()).isEqualTo(201);
                            ids[i] = ServiceFixture.JSON.readTree(s.body()).get("id").asLong();
                        }
                        for (long id : ids) {
                            JsonNode g;
                            do {
                                HttpResponse<String> r = http.send(HttpRequest.newBuilder(f.uri("/goals/" + id + "?wait=5000"))
                                        .build(), HttpResponse.BodyHandlers.ofString());
                                assertThat(r.statusCode()).isEqualTo(200);
                                g = ServiceFixture.JSON.readTree(r.body());
                            } while (g.get("ended").isNull());
                            assertThat(g.get("status").asText()).as(g.toString()).isEqualTo("SUCCEEDED");
                        }
                        return ids;
                    }));
                }
                go.countDown();
                Set<Long> all = new HashSet<>();
                for (Future<long[]> r : results) {
                    for (long id : r.get(60, TimeUnit.SECONDS)) {
                        assertThat(all.add(id)).as("goal ids are unique").isTrue();
                    }
                }
                assertThat(all).hasSize(CLIENTS * 3);
                assertThat(ServiceFixture.json(f.get("/goals?status=SUCCEEDED")).size()).isEqualTo(CLIENTS * 3);
            } finally {
                threads.shutdownNow();
            }
            long deadline = System.currentTimeMillis() + 2_000;
            while (f.service.getRequestsInFlight() > 0 && System.currentTimeMillis() < deadline) {
                Thread.sleep(10);
            }
            assertThat(f.service.getRequestsInFlight()).as("every request answered").isZero();
        }
    }
}
