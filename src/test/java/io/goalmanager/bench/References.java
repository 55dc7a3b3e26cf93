package io.goalmanager.bench;

import com.sun.net.httpserver.HttpServer;
import io.goalmanager.GoalManagerImpl;

import java.io.IOException;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicLong;

/**
 * Reference figures for {@link ServiceBench}, measured on the same machine at the same time: what the
 * goal layer does without HTTP, and what the JDK's HTTP server does with an empty handler (bare Jetty is
 * {@link BareJetty}, measured in the rounds).
 * They say which part limits the service.
 */
final class References {
    private References() {
    }

    /** The same one-step goals, submitted and joined in-process by {@code clients} threads. */
    static void goalsInProcess(GoalManagerImpl gm, int clients, double seconds) throws InterruptedException {
        AtomicBoolean stop = new AtomicBoolean();
        AtomicLong done = new AtomicLong();
        List<Thread> threads = new ArrayList<>();
        for (int c = 0; c < clients; c++) {
            Thread t = new Thread(() -> {
                while (!stop.get()) {
                    gm.joinOnGoal(gm.submitGoal("step()"), 10_000);
                    done.incrementAndGet();
                }
            }, "bench-inprocess-" + c);
            threads.add(t);
            t.start();
        }
        long cpu0 = ServiceBench.processCpuNanos();
        long t0 = System.nanoTime();
        Thread.sleep((long) (seconds * 1000));
        stop.set(true);
        double elapsed = (System.nanoTime() - t0) / 1e9;
        long n = done.get();
        long cpu1 = ServiceBench.processCpuNanos();
        for (Thread t : threads) {
            t.join(10_000);
        }
        System.out.printf(Locale.ROOT, "service.reference.goals_in_process: %.0f goals/s (no HTTP)%n", n / elapsed);
        System.out.printf(Locale.ROOT, "service.reference.goals_in_process.cpu_per_goal: %.1f us%n", (cpu1 - cpu0) / 1e3 / n);
    }

    /** A fixed goal object, the answer of both empty handlers. */
    private static final byte[] BODY = "{\"id\":1,\"status\":\"SUCCEEDED\"}".getBytes(StandardCharsets.UTF_8);

    /** Requests per second and latency of the JDK server with a handler that answers a fixed goal object. */
    static void bareHttp(int clients, double seconds) throws IOException, InterruptedException {
        HttpServer server = HttpServer.create(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0), 512);
        ExecutorService pool = Executors.newFixedThreadPool(16);
        server.createContext("/", ex -> {
            ex.getRequestBody().readAllBytes();
            ex.getResponseHeaders().set("Content-Type", "application/json; charset=utf-8");
            ex.sendResponseHeaders(200, BODY.length);
            try (OutputStream o = ex.getResponseBody()) {
                o.write(BODY);
            }
        });
        server.setExecutor(pool);
        server.start();
        try {
            load("service.reference.bare_jdk_http", server.getAddress().getPort(), clients, seconds);
        } finally {
            server.stop(0);
            pool.shutdownNow();
        }
    }

    /** The benchmark's clients send requests as fast as they are answered; prints requests/s and the median latency. */
    private static void load(String name, int port, int clients, double seconds) throws IOException {
        ServiceBench.Result r = NioLoad.run(port, clients, seconds, NioLoad.Flow.ONE_REQUEST);
        double rps = r.perSecond();
        System.out.printf(Locale.ROOT, "%s: %.0f requests/s (empty handler; %.0f goals/s at two requests a goal)%n", name, rps, rps / 2);
        System.out.printf(Locale.ROOT, "%s.latency_median: %.3f ms%n", name, ServiceBench.percentile(r.latencyNanos(), 0.5) / 1e6);
    }
}
