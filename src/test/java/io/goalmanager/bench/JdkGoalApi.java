package io.goalmanager.bench;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import com.sun.net.httpserver.HttpExchange;
import com.sun.net.httpserver.HttpServer;
import io.goalmanager.GoalManagerImpl;
import io.goalmanager.goal.Goal;
import io.goalmanager.goal.GoalInfo;
import io.goalmanager.goal.GoalListener;

import java.io.IOException;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.nio.charset.StandardCharsets;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.ScheduledFuture;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;

/**
 * For comparison only: the benchmark's part of the API ({@code POST /goals[?wait=MS]},
 * {@code GET /goals/{id}?wait=MS}) on the JDK's {@code com.sun.net.httpserver}, as the service ran
 * before it moved to Jetty: 16 worker threads, {@code TCP_NODELAY}, a long poll waiting up to 1 ms on
 * its worker and then parked without a thread until its goal ends. No checks, limits or logging, so
 * it is the JDK server's best case. Not part of the product.
 */
final class JdkGoalApi implements AutoCloseable {
    private static final long SPIN_MILLIS = 1;

    private final GoalManagerImpl gm;
    private final HttpServer server;
    private final ExecutorService pool = Executors.newFixedThreadPool(16, r -> {
        Thread t = new Thread(r, "bench-jdk-worker");
        t.setDaemon(true);
        return t;
    });
    private final ScheduledExecutorService timer = Executors.newSingleThreadScheduledExecutor(r -> {
        Thread t = new Thread(r, "bench-jdk-timer");
        t.setDaemon(true);
        return t;
    });
    private final ObjectMapper json = new ObjectMapper();
    private final Map<Long, List<Runnable>> parked = new ConcurrentHashMap<>();
    private final GoalListener listener = this::goalChanged;

    JdkGoalApi(GoalManagerImpl gm) throws IOException {
        this.gm = gm;
        if (System.getProperty("sun.net.httpserver.nodelay") == null) {
            // without it each answer waits ~40 ms for Nagle's algorithm and delayed ACKs
            System.setProperty("sun.net.httpserver.nodelay", "true");
        }
        server = HttpServer.create(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0), 512);
        server.createContext("/goals", this::handle);
        server.setExecutor(pool);
        gm.addGoalListener(listener);
        server.start();
    }

    int port() {
        return server.getAddress().getPort();
    }

    private void handle(HttpExchange ex) throws IOException {
        try {
            String path = ex.getRequestURI().getPath();
            long wait = waitParam(ex.getRequestURI().getRawQuery());
            if (ex.getRequestMethod().equals("POST") && path.equals("/goals")) {
                JsonNode body = json.readTree(ex.getRequestBody().readAllBytes());
                long id = gm.submitGoal(body.get("goal").asText());
                ex.getResponseHeaders().set("Location", "/goals/" + id);
                if (wait > 0) {
                    answerWhenDone(ex, gm.getGoal(id), wait, 201);
                } else {
                    ObjectNode n = json.createObjectNode().put("id", id).put("status", gm.getGoalStatus(id).name());
                    send(ex, 201, json.writeValueAsBytes(n));
                }
            } else if (ex.getRequestMethod().equals("GET") && path.startsWith("/goals/")) {
                Goal g = gm.getGoal(Long.parseLong(path.substring("/goals/".length())));
                answerWhenDone(ex, g, wait, 200);
            } else {
                send(ex, 404, "{\"error\":\"no such path\"}".getBytes(StandardCharsets.UTF_8));
            }
        } catch (RuntimeException e) {
            send(ex, 400, "{\"error\":\"bad request\"}".getBytes(StandardCharsets.UTF_8));
        }
    }

    private static long waitParam(String q) {
        if (q == null || !q.startsWith("wait=")) {
            return 0;
        }
        return Long.parseLong(q.substring(5));
    }

    private void answerWhenDone(HttpExchange ex, Goal g, long wait, int status) throws IOException {
        if (wait > 0 && !g.getStatus().isTerminated()) {
            gm.joinOnGoal(g.getId(), Math.min(wait, SPIN_MILLIS));
        }
        if (wait <= SPIN_MILLIS || g.getStatus().isTerminated()) {
            send(ex, status, goalJson(g.info()));
            return;
        }
        AtomicBoolean done = new AtomicBoolean();
        Runnable answer = () -> {
            if (done.compareAndSet(false, true)) {
                pool.execute(() -> {
                    try {
                        send(ex, status, goalJson(g.info()));
                    } catch (IOException e) {
                        ex.close();
                    }
                });
            }
        };
        parked.computeIfAbsent(g.getId(), k -> new CopyOnWriteArrayList<>()).add(answer);
        ScheduledFuture<?> t = timer.schedule(answer, wait, TimeUnit.MILLISECONDS);
        if (g.getStatus().isTerminated()) {
            t.cancel(false);
            answer.run();
        }
    }

    private void goalChanged(GoalInfo g) {
        if (g.status().isTerminated() && !parked.isEmpty()) {
            List<Runnable> ws = parked.remove(g.id());
            if (ws != null) {
                ws.forEach(Runnable::run);
            }
        }
    }

    private byte[] goalJson(GoalInfo g) throws IOException {
        ObjectNode n = json.createObjectNode();
        n.put("id", g.id()).put("goal", g.goal()).put("actor", g.actor()).put("type", g.type().name())
                .put("status", g.status().name()).put("actionStatus", g.actionStatus().name())
                .put("failCondition", g.failCondition());
        n.put("submitted", g.submitted());
        if (g.started() > 0) {
            n.put("started", g.started());
        } else {
            n.putNull("started");
        }
        if (g.ended() > 0) {
            n.put("ended", g.ended());
        } else {
            n.putNull("ended");
        }
        return json.writeValueAsBytes(n);
    }

    private static void send(HttpExchange ex, int status, byte[] body) throws IOException {
        ex.getResponseHeaders().set("Content-Type", "application/json; charset=utf-8");
        ex.getResponseHeaders().set("Cache-Control", "no-store");
        ex.sendResponseHeaders(status, body.length);
        try (OutputStream o = ex.getResponseBody()) {
            o.write(body);
        }
    }

    @Override
    public void close() {
        gm.removeGoalListener(listener);
        server.stop(0);
        pool.shutdownNow();
        timer.shutdownNow();
    }
}
