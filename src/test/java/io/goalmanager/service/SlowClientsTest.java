package io.goalmanager.service;

import io.goalmanager.testsupport.LogCapture;
import org.junit.jupiter.api.Test;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStream;
import java.net.Socket;
import java.net.http.HttpResponse;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * Clients that are slow on purpose cost their connections, not the server's threads: slowloris
 * headers, event subscribers that never read, idle subscribers, a subscriber that falls behind.
 */
class SlowClientsTest {
    private static final int SLOW = 64;
    private static final int SAMPLES = 400;

    /** Median latency in ms of {@code SAMPLES} goals submitted and waited for in one request each. */
    private static double healthyMedianMillis(ServiceFixture f) {
        double[] ms = new double[SAMPLES];
        for (int i = 0; i < SAMPLES; i++) {
            long t0 = System.nanoTime();
            HttpResponse<String> r = f.post("/goals?wait=5000", "{\"goal\": \"quick()\"}");
            ms[i] = (System.nanoTime() - t0) / 1e6;
            assertThat(r.statusCode()).isEqualTo(201);
            assertThat(ServiceFixture.json(r).get("status").asText()).isEqualTo("SUCCEEDED");
        }
        Arrays.sort(ms);
        return ms[SAMPLES / 2];
    }

    private static Socket connect(ServiceFixture f, int receiveBuffer) throws IOException {
        Socket s = new Socket();
        if (receiveBuffer > 0) {
            s.setReceiveBufferSize(receiveBuffer);
        }
        s.connect(f.service.getAddress(), 5_000);
        return s;
    }

    private static void write(Socket s, String text) throws IOException {
        s.getOutputStream().write(text.getBytes(StandardCharsets.US_ASCII));
        s.getOutputStream().flush();
    }

    private static void awaitSubscribers(ServiceFixture f, int n) throws InterruptedException {
        long deadline = System.currentTimeMillis() + 20_000;
        while (f.service.getEventSubscribers() != n && System.currentTimeMillis() < deadline) {
            Thread.sleep(10);
        }
        assertThat(f.service.getEventSubscribers()).isEqualTo(n);
    }

    @Test
    void slowlorisHeadersAndSubscribersThatNeverReadDoNotSlowAHealthyClient() throws Exception {
        // the request time is long here: the slow clients must stay for the whole measurement, not be cut
        try (ServiceFixture f = ServiceFixture.start(c -> c.requestTimeoutMillis(120_000).writeTimeoutMillis(120_000))) {
            healthyMedianMillis(f); // warm-up
            double quiet = healthyMedianMillis(f);
            List<Socket> slow = new ArrayList<>();
            AtomicBoolean stop = new AtomicBoolean();
            Thread drip = null;
            try {
                for (int i = 0; i < SLOW; i++) {
                    Socket s = connect(f, 1024);
                    write(s, "GET /events HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n"); // and never a byte read
                    slow.add(s);
                }
                awaitSubscribers(f, SLOW);
                List<Socket> loris = new ArrayList<>();
                for (int i = 0; i < SLOW; i++) {
                    loris.add(connect(f, 0));
                }
                slow.addAll(loris);
                byte[] head = ("GET /goals HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Slow: " + "a".repeat(4_000)).getBytes(StandardCharsets.US_ASCII);
                drip = new Thread(() -> {
                    // one byte per client every 50 ms: headers that never end
                    for (int at = 0; at < head.length && !stop.get(); at++) {
                        for (Socket s : loris) {
                            try {
                                s.getOutputStream().write(head[at]);
                                s.getOutputStream().flush();
                            } catch (IOException e) {
                                return; // the server gave up on it: the test below says whether too early
                            }
                        }
                        try {
                            Thread.sleep(50);
                        } catch (InterruptedException e) {
                            return;
                        }
                    }
                }, "test-slowloris");
                drip.setDaemon(true);
                drip.start();
                Thread.sleep(300); // every slow client is in its headers
                double loaded = healthyMedianMillis(f);
                assertThat(loaded).as("median with %d slowloris and %d stalled subscribers (quiet: %.2f ms)", SLOW, SLOW, quiet)
                        .isLessThan(20.0).isLessThan(3 * quiet + 5);
                assertThat(f.service.getConnections()).as("the slow clients were all still connected")
                        .isGreaterThanOrEqualTo(2 * SLOW);
            } finally {
                stop.set(true);
                if (drip != null) {
                    drip.interrupt();
                }
                for (Socket s : slow) {
                    s.close();
                }
            }
        }
    }

    @Test
    void manyIdleSubscribersLeaveRoomForANewOne() throws Exception {
        int idle = 100;
        try (ServiceFixture f = ServiceFixture.start()) {
            List<Socket> subscribers = new ArrayList<>();
            try {
                for (int i = 0; i < idle; i++) {
                    Socket s = connect(f, 0);
                    write(s, "GET /events HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");
                    subscribers.add(s);
                }
                awaitSubscribers(f, idle);
                try (EventStreamTest.Reader r = EventStreamTest.subscribe(f, "?types=goal")) {
                    assertThat(f.service.getEventSubscribers()).isEqualTo(idle + 1);
                    long id = f.submit("quick()");
                    EventStreamTest.Event e = r.next();
                    assertThat(e.type()).isEqualTo("goal");
                    assertThat(e.data().get("goal").get("id").asLong()).isEqualTo(id);
                    assertThat(f.get("/goals?limit=1").statusCode()).isEqualTo(200);
                }
            } finally {
                for (Socket s : subscribers) {
                    s.close();
                }
            }
        }
    }

    @Test
    void parkedLongPollsAndQuietStreamsOutlastTheIdleTimeout() throws Exception {
        try (ServiceFixture f = ServiceFixture.start(c -> c.idleTimeoutMillis(300).heartbeatMillis(60_000));
             EventStreamTest.Reader events = EventStreamTest.subscribe(f, "?types=belief")) {
            long id = f.submit("sleepy(1500)");
            HttpResponse<String> r = f.get("/goals/" + id + "?wait=20000");
            assertThat(r.statusCode()).isEqualTo(200);
            assertThat(ServiceFixture.json(r).get("status").asText()).as("answered when the goal ended, not cut").isEqualTo("SUCCEEDED");
            // the stream was quiet all that time, without heartbeats
            f.gm.getStateMachine().assertFact("still(open)");
            assertThat(events.next().data().get("fact").asText()).isEqualTo("still(open)");
            // an idle keep-alive connection without a request is closed after the idle time
            try (Socket idle = connect(f, 0)) {
                idle.setSoTimeout(10_000);
                long t0 = System.nanoTime();
                assertThat(idle.getInputStream().read()).isEqualTo(-1);
                assertThat((System.nanoTime() - t0) / 1_000_000).isLessThan(8_000);
            }
        }
    }

    @Test
    void connectionsAreCappedAndAClosedOneMakesRoom() throws Exception {
        try (ServiceFixture f = ServiceFixture.start(c -> c.maxConnections(4))) {
            List<Socket> idle = new ArrayList<>();
            try {
                for (int i = 0; i < 4; i++) {
                    idle.add(connect(f, 0));
                }
                long deadline = System.currentTimeMillis() + 10_000;
                while (f.service.getConnections() < 4 && System.currentTimeMillis() < deadline) {
                    Thread.sleep(10);
                }
                CompletableFuture<RawHttp.Answer> fifth = CompletableFuture.supplyAsync(() -> {
                    try {
                        return RawHttp.send(f.service.getAddress(), "GET", "/goals", java.util.Map.of("Host", "127.0.0.1"), null);
                    } catch (IOException e) {
                        throw new IllegalStateException(e);
                    }
                });
                Thread.sleep(500);
                assertThat(fifth).as("not accepted while 4 connections are open").isNotDone();
                idle.remove(0).close();
                assertThat(fifth.get(10, TimeUnit.SECONDS).status()).isEqualTo(200);
            } finally {
                for (Socket s : idle) {
                    s.close();
                }
            }
        }
    }

    @Test
    void theSubscriberLimitIsStillA503() throws Exception {
        try (ServiceFixture f = ServiceFixture.start(c -> c.maxEventSubscribers(3))) {
            List<Socket> subscribers = new ArrayList<>();
            try {
                for (int i = 0; i < 3; i++) {
                    Socket s = connect(f, 0);
                    write(s, "GET /events HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");
                    subscribers.add(s);
                }
                awaitSubscribers(f, 3);
                HttpResponse<String> r = f.get("/events");
                assertThat(r.statusCode()).isEqualTo(503);
                assertThat(ServiceFixture.json(r).get("error").asText()).contains("too many event subscribers (at most 3)");
            } finally {
                for (Socket s : subscribers) {
                    s.close();
                }
            }
        }
    }

    @Test
    void aFullSubscriberGetsOverflowAndOnlyItIsDropped() throws Exception {
        int events = 1_500;
        try (LogCapture log = LogCapture.of(EventHub.class);
             ServiceFixture f = ServiceFixture.start(c -> c.eventQueueBytes(128 * 1024).writeTimeoutMillis(120_000));
             EventStreamTest.Reader reading = EventStreamTest.subscribe(f, "?types=belief");
             Socket paused = connect(f, 4096)) {
            write(paused, "GET /events?types=belief HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");
            awaitSubscribers(f, 2);
            // the paused client's reader starts the moment its subscription is dropped
            CountDownLatch resume = new CountDownLatch(1);
            CompletableFuture<List<String>> pausedSaw = CompletableFuture.supplyAsync(() -> {
                try {
                    resume.await();
                    return eventTypes(paused.getInputStream());
                } catch (IOException | InterruptedException e) {
                    throw new IllegalStateException(e);
                }
            });
            String pad = "x".repeat(4_000);
            int n = 0;
            while (n < events) {
                for (int i = 0; i < 20; i++, n++) {
                    f.gm.getStateMachine().assertFact("big(" + n + ",\"" + pad + "\")");
                }
                for (int got = 0; got < 20; got++) {
                    assertThat(reading.next().type()).as("the reading subscriber keeps up and stays").isEqualTo("belief");
                }
                if (f.service.getEventSubscribers() == 1) {
                    resume.countDown();
                }
            }
            resume.countDown();
            awaitSubscribers(f, 1);
            List<String> seen = pausedSaw.get(30, TimeUnit.SECONDS);
            assertThat(seen).as("the paused subscriber's stream").isNotEmpty();
            assertThat(seen.get(seen.size() - 1)).as("its last event, then the stream ends").isEqualTo("overflow");
            assertThat(seen.subList(0, seen.size() - 1)).containsOnly("hello", "belief");
            assertThat(seen.size()).as("it was dropped before the end").isLessThan(events);
            // the other one goes on
            f.gm.getStateMachine().assertFact("after(overflow)");
            EventStreamTest.Event e = reading.next();
            assertThat(e.data().get("fact").asText()).isEqualTo("after(overflow)");
            assertThat(f.service.getEventSubscribers()).isEqualTo(1);
            assertThat(log.text()).containsOnlyOnce("is too slow: more than 10000 events or 131072 bytes waiting, disconnected");
        }
    }

    /** The {@code event:} types of a raw event stream (status, headers, chunked body), read to its end. */
    private static List<String> eventTypes(InputStream in) throws IOException {
        java.io.ByteArrayOutputStream body = new java.io.ByteArrayOutputStream();
        String line;
        while ((line = rawLine(in)) != null && !line.isEmpty()) {
            // status line and headers
        }
        while ((line = rawLine(in)) != null) {
            int size = Integer.parseInt(line.trim(), 16);
            if (size == 0) {
                break; // the last chunk: the stream ended
            }
            body.write(in.readNBytes(size));
            rawLine(in);
        }
        List<String> types = new ArrayList<>();
        BufferedReader r = new BufferedReader(new java.io.StringReader(body.toString(StandardCharsets.UTF_8)));
        while ((line = r.readLine()) != null) {
            if (line.startsWith("event: ")) {
                types.add(line.substring(7));
            }
        }
        return types;
    }

    private static String rawLine(InputStream in) throws IOException {
        StringBuilder b = new StringBuilder();
        int c;
        while ((c = in.read()) >= 0 && c != '\n') {
            if (c != '\r') {
                b.append((char) c);
            }
        }
        return c < 0 && b.length() == 0 ? null : b.toString();
    }
}
