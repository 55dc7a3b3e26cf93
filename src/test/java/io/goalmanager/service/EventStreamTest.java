package io.goalmanager.service;

import com.fasterxml.jackson.databind.JsonNode;
import io.goalmanager.testsupport.LogCapture;
import org.junit.jupiter.api.Test;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.io.OutputStream;
import java.net.Socket;
import java.net.http.HttpResponse;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;

import static org.assertj.core.api.Assertions.assertThat;

/** {@code GET /events}: the server-sent events of a goal's life, filters, heartbeats and slow subscribers. */
class EventStreamTest {

    /** One parsed SSE event. */
    record Event(long id, String type, JsonNode data) {
    }

    /** Reads SSE events from a stream on its own thread into a queue. */
    static final class Reader implements AutoCloseable {
        final BlockingQueue<Event> events = new LinkedBlockingQueue<>();
        final BlockingQueue<String> comments = new LinkedBlockingQueue<>();
        private final InputStream in;
        private final Thread thread;

        Reader(InputStream in) {
            this.in = in;
            this.thread = new Thread(this::run, "test-sse-reader");
            thread.setDaemon(true);
            thread.start();
        }

        private void run() {
            try (BufferedReader r = new BufferedReader(new InputStreamReader(in, StandardCharsets.UTF_8))) {
                long id = 0;
                String type = null;
                String data = null;
                String line;
                while ((line = r.readLine()) != null) {
                    if (line.isEmpty()) {
                        if (data != null) {
                            events.add(new Event(id, type, ServiceFixture.JSON.readTree(data)));
                        }
                        type = null;
                        data = null;
                    } else if (line.startsWith(":")) {
                        comments.add(line);
                    } else if (line.startsWith("id: ")) {
                        id = Long.parseLong(line.substring(4));
                    } else if (line.startsWith("event: ")) {
                        type = line.substring(7);
                    } else if (line.startsWith("data: ")) {
                        data = line.substring(6);
                    }
                }
                events.add(new Event(-1, "end", null));
            } catch (IOException e) {
                events.add(new Event(-1, "end", null));
            }
        }

        Event next() throws InterruptedException {
            Event e = events.poll(10, TimeUnit.SECONDS);
            assertThat(e).as("an event within 10 s").isNotNull();
            return e;
        }

        @Override
        public void close() throws IOException {
            in.close();
        }
    }

    static Reader subscribe(ServiceFixture f, String query) throws Exception {
        HttpResponse<InputStream> r = f.http.send(f.request("/events" + query).build(), HttpResponse.BodyHandlers.ofInputStream());
        assertThat(r.statusCode()).isEqualTo(200);
        assertThat(r.headers().firstValue("Content-Type").orElse("")).startsWith("text/event-stream");
        Reader reader = new Reader(r.body());
        Event hello = reader.next();
        assertThat(hello.type()).isEqualTo("hello");
        assertThat(hello.data().get("type").asText()).isEqualTo("hello");
        return reader;
    }

    @Test
    void aGoalsLifeArrivesAsEvents() throws Exception {
        try (ServiceFixture f = ServiceFixture.start(); Reader events = subscribe(f, "")) {
            long id = f.submit("at(self,lab)");
            List<String> seen = new ArrayList<>();
            long lastId = 1;
            while (true) {
                Event e = events.next();
                assertThat(e.data().get("type").asText()).isEqualTo(e.type());
                assertThat(e.id()).isGreaterThan(lastId);
                lastId = e.id();
                switch (e.type()) {
                    case "goal" -> {
                        JsonNode g = e.data().get("goal");
                        assertThat(g.get("id").asLong()).isEqualTo(id);
                        seen.add("goal " + g.get("status").asText());
                    }
                    case "actionStarted", "actionEnded" -> {
                        assertThat(e.data().get("goalId").asLong()).isEqualTo(id);
                        seen.add(e.type() + " " + e.data().get("action").asText() + " " + e.data().get("status").asText());
                    }
                    case "belief" -> seen.add("belief " + e.data().get("change").asText() + " " + e.data().get("fact").asText()
                            + " by " + e.data().get("goalId").asLong());
                    default -> seen.add(e.type());
                }
                if (seen.get(seen.size() - 1).equals("goal SUCCEEDED")) {
                    break;
                }
            }
            assertThat(seen).containsSubsequence("goal PENDING", "goal ACTIVE", "actionStarted goTo(self,lab) INITIALIZED",
                    "belief assert at(self,lab) by " + id, "actionEnded goTo(self,lab) SUCCESS", "goal SUCCEEDED");
            // a change made over the API is an event too
            f.post("/beliefs", "{\"assert\": \"door(open)\"}");
            Event b = events.next();
            assertThat(b.type()).isEqualTo("belief");
            assertThat(b.data().get("fact").asText()).isEqualTo("door(open)");
            assertThat(b.data().get("goalId").isNull()).isTrue();
            assertThat(b.data().get("source").asText()).isEqualTo("http");
        }
    }

    @Test
    void typesSelectTheEventsAndUnknownTypesAre400() throws Exception {
        try (ServiceFixture f = ServiceFixture.start(); Reader events = subscribe(f, "?types=belief")) {
            f.awaitGoal(f.submit("at(self,attic)"));
            Event e = events.next();
            assertThat(e.type()).isEqualTo("belief");
            assertThat(e.data().get("fact").asText()).isEqualTo("at(self,attic)");
            assertThat(events.events.poll(200, TimeUnit.MILLISECONDS)).isNull();
            HttpResponse<String> bad = f.get("/events?types=goal,weather");
            assertThat(bad.statusCode()).isEqualTo(400);
            assertThat(ServiceFixture.json(bad).get("error").asText()).contains("weather");
        }
    }

    @Test
    void idleStreamsGetHeartbeats() throws Exception {
        try (ServiceFixture f = ServiceFixture.start(c -> c.heartbeatMillis(100)); Reader events = subscribe(f, "")) {
            assertThat(events.comments.poll(5, TimeUnit.SECONDS)).isEqualTo(": keep-alive");
        }
    }

    @Test
    void aSubscriberThatDoesNotReadIsDisconnectedWithoutSlowingGoals() throws Exception {
        try (LogCapture log = LogCapture.of(EventHub.class);
             ServiceFixture f = ServiceFixture.start(c -> c.eventQueueCapacity(200).writeTimeoutMillis(60_000));
             Reader reading = subscribe(f, "?types=belief");
             Socket stalled = new Socket()) {
            stalled.setReceiveBufferSize(4096);
            stalled.connect(f.service.getAddress(), 2_000);
            OutputStream out = stalled.getOutputStream();
            out.write("GET /events HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n".getBytes(StandardCharsets.US_ASCII));
            out.flush();
            long deadline = System.currentTimeMillis() + 5_000;
            while (f.service.getEventSubscribers() < 2 && System.currentTimeMillis() < deadline) {
                Thread.sleep(10);
            }
            assertThat(f.service.getEventSubscribers()).isEqualTo(2);
            // large events in batches the reading client keeps up with; the stalled client's socket
            // buffers fill, then its queue
            String pad = "x".repeat(4_000);
            long publishing = 0;
            int n = 0;
            for (int batch = 0; batch < 40; batch++) {
                long t0 = System.nanoTime();
                for (int i = 0; i < 100; i++, n++) {
                    f.gm.getStateMachine().assertFact("big(" + n + ",\"" + pad + "\")");
                }
                publishing += System.nanoTime() - t0;
                for (int got = 0; got < 100; ) {
                    Event e = reading.next();
                    assertThat(e.type()).as("the reading subscriber is not dropped").isEqualTo("belief");
                    got++;
                }
            }
            // waiting for the stalled client would take the write time (60 s); the rest is CPU shared with the readers
            assertThat(publishing / 1_000_000).as("publishing never waits for a client").isLessThan(20_000);
            deadline = System.currentTimeMillis() + 10_000;
            while (f.service.getEventSubscribers() > 1 && System.currentTimeMillis() < deadline) {
                Thread.sleep(10);
            }
            assertThat(f.service.getEventSubscribers()).as("the stalled subscriber is dropped").isEqualTo(1);
            assertThat(log.text()).contains("WARN  event subscriber 127.0.0.1 is too slow: more than 200 events");
        }
    }

    @Test
    void closingTheServiceEndsStreamsWithAShutdownEvent() throws Exception {
        ServiceFixture f = ServiceFixture.start();
        try (Reader events = subscribe(f, "")) {
            f.service.close();
            Event e = events.next();
            assertThat(e.type()).isEqualTo("shutdown");
            assertThat(events.next().type()).isEqualTo("end");
        } finally {
            f.close();
        }
    }
}
