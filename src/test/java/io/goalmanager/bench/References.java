package io.goalmanager.bench;

import com.sun.net.httpserver.HttpServer;
import io.goalmanager.GoalManagerImpl;
import org.eclipse.jetty.http.HttpHeader;
import org.eclipse.jetty.server.Handler;
import org.eclipse.jetty.server.HttpConfiguration;
import org.eclipse.jetty.server.HttpConnectionFactory;
import org.eclipse.jetty.server.Request;
import org.eclipse.jetty.server.Response;
import org.eclipse.jetty.server.Server;
import org.eclipse.jetty.server.ServerConnector;
import org.eclipse.jetty.util.Callback;
import org.eclipse.jetty.util.thread.QueuedThreadPool;

import java.io.IOException;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.nio.ByteBuffer;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicLong;

/**
 * Reference figures for {@link ServiceBench}, measured on the same machine at the same time: what the
 * goal layer does without HTTP, and what Jetty and the JDK's HTTP server do with an empty handler.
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
        long t0 = System.nanoTime();
        Thread.sleep((long) (seconds * 1000));
        stop.set(true);
        double elapsed = (System.nanoTime() - t0) / 1e9;
        for (Thread t : threads) {
            t.join(10_000);
        }
        System.out.printf(Locale.ROOT, "service.reference.goals_in_process: %.0f goals/s (no HTTP)%n", done.get() / elapsed);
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

    /** The same with Jetty (the service's server, configured alike) and a non-blocking empty handler. */
    static void bareJetty(int clients, double seconds) throws Exception {
        QueuedThreadPool pool = new QueuedThreadPool(16 + 3, 4);
        pool.setName("bench-bare-jetty");
        pool.setDaemon(true);
        pool.setReservedThreads(1);
        Server server = new Server(pool);
        HttpConfiguration http = new HttpConfiguration();
        http.setSendServerVersion(false);
        ServerConnector connector = new ServerConnector(server, 1, 1, new HttpConnectionFactory(http));
        connector.setHost("127.0.0.1");
        server.addConnector(connector);
        server.setHandler(new Handler.Abstract.NonBlocking() {
            @Override
            public boolean handle(Request request, Response response, Callback callback) {
                response.setStatus(200);
                response.getHeaders().put(HttpHeader.CONTENT_TYPE, "application/json; charset=utf-8");
                response.write(true, ByteBuffer.wrap(BODY), callback);
                return true;
            }
        });
        server.start();
        try {
            load("service.reference.bare_jetty", connector.getLocalPort(), clients, seconds);
        } finally {
            server.stop();
        }
    }

    /** {@code clients} keep-alive clients GET as fast as they can; prints requests/s and the median latency. */
    private static void load(String name, int port, int clients, double seconds) throws IOException, InterruptedException {
        AtomicBoolean stop = new AtomicBoolean();
        AtomicLong done = new AtomicLong();
        List<Thread> threads = new ArrayList<>();
        List<long[]> latencies = new ArrayList<>();
        int[] counts = new int[clients];
        for (int c = 0; c < clients; c++) {
            BenchHttp http = new BenchHttp("127.0.0.1", port);
            long[] lat = new long[1 << 20];
            latencies.add(lat);
            int me = c;
            Thread t = new Thread(() -> {
                try (http) {
                    while (!stop.get()) {
                        long t0 = System.nanoTime();
                        http.get("/goals/1");
                        if (counts[me] < lat.length) {
                            lat[counts[me]] = System.nanoTime() - t0;
                        }
                        counts[me]++;
                        done.incrementAndGet();
                    }
                } catch (IOException e) {
                    System.err.println("bench reference client: " + e);
                }
            }, "bench-bare-" + c);
            threads.add(t);
            t.start();
        }
        long t0 = System.nanoTime();
        Thread.sleep((long) (seconds * 1000));
        stop.set(true);
        double elapsed = (System.nanoTime() - t0) / 1e9;
        for (Thread t : threads) {
            t.join(10_000);
        }
        int kept = 0;
        for (int c = 0; c < clients; c++) {
            kept += Math.min(counts[c], latencies.get(c).length);
        }
        long[] all = new long[kept];
        int k = 0;
        for (int c = 0; c < clients; c++) {
            int n = Math.min(counts[c], latencies.get(c).length);
            System.arraycopy(latencies.get(c), 0, all, k, n);
            k += n;
        }
        Arrays.sort(all);
        double rps = done.get() / elapsed;
        System.out.printf(Locale.ROOT, "%s: %.0f requests/s (empty handler; %.0f goals/s at two requests a goal)%n", name, rps, rps / 2);
        System.out.printf(Locale.ROOT, "%s.latency_median: %.3f ms%n", name, ServiceBench.percentile(all, 0.5) / 1e6);
    }
}
