package io.goalmanager.bench;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import io.goalmanager.GoalManagerImpl;
import io.goalmanager.asl.LoadResult;
import io.goalmanager.service.AgentService;
import io.goalmanager.service.ServiceConfig;

import java.io.IOException;
import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.charset.StandardCharsets;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicLong;

/**
 * Benchmark {@code service}: the HTTP API in-process on loopback; concurrent clients each submit a
 * one-step goal ({@code POST /goals}) and long-poll it ({@code GET /goals/{id}?wait=}) until it
 * SUCCEEDED, again and again. Prints goals per second and the submit-to-SUCCEEDED latency, against
 * the targets (5,000 goals/s, 5 ms median); then the same with {@code POST /goals?wait=} (one round
 * trip per goal) as {@code service.submit_wait.*}.
 *
 * <pre>
 * bin/bench service [--clients 16] [--rounds 3] [--seconds 4] [--warmup 5] [--client socket|jdk] [--server both|jetty|jdk]
 * </pre>
 *
 * <p>The service (on Jetty) is measured beside {@link JdkGoalApi}, the same two requests on the JDK's
 * HTTP server as the service ran before, each with a Goal Manager of its own ({@code service.jdk.*},
 * and {@code service.ratio_vs_jdk}): in rounds that alternate the two, each figure the median of the
 * rounds. Reference figures follow (skip them
 * with {@code --no-reference}): the same goals submitted in-process without HTTP, and both servers
 * with an empty handler under the same clients, the ceiling of any service on them on this machine
 * at this moment.
 *
 * <p>{@code --client socket} (the default) is a minimal keep-alive HTTP/1.1 client, {@code jdk} the
 * JDK's {@code java.net.http.HttpClient}. Clients run in the same process as the server and share its
 * cores, so a heavier client lowers the figures. The access log is off (one line per request would
 * measure the console).
 */
public final class ServiceBench {
    static final double TARGET_GOALS_PER_SECOND = 5_000;
    static final double TARGET_MEDIAN_MS = 5;
    private static final String SCRIPT = "() = step() {\n    !x = op:+(1, 2);\n}\n";
    private static final byte[] SUBMIT = "{\"goal\": \"step()\"}".getBytes(StandardCharsets.UTF_8);

    private ServiceBench() {
    }

    /** One benchmark client: submit, then poll the goal (its id) until terminal; returns the final status. */
    private interface Client extends AutoCloseable {
        long submit() throws IOException, InterruptedException;

        String poll(long id) throws IOException, InterruptedException;

        /** {@code POST /goals?wait=}: submit and wait in one request; the status then. */
        String submitAndWait() throws IOException, InterruptedException;

        @Override
        void close() throws IOException;
    }

    /** Figures of one flow: goals done, time, latencies (sorted), failures. */
    record Result(long goals, double seconds, long[] latencyNanos, long errors) {
        double perSecond() {
            return goals / seconds;
        }
    }

    public static void main(String[] args) throws Exception {
        int clients = 16;
        double seconds = 4;
        int rounds = 3;
        double warmup = 5;
        String kind = "socket";
        String servers = "both";
        boolean reference = true;
        for (int i = 0; i < args.length; i++) {
            switch (args[i]) {
                case "--no-reference" -> reference = false;
                case "--clients" -> clients = Integer.parseInt(args[++i]);
                case "--seconds" -> seconds = Double.parseDouble(args[++i]);
                case "--rounds" -> rounds = Integer.parseInt(args[++i]);
                case "--warmup" -> warmup = Double.parseDouble(args[++i]);
                case "--client" -> kind = args[++i];
                case "--server" -> servers = args[++i];
                default -> {
                    System.err.println("usage: bin/bench service [--clients N] [--rounds R] [--seconds S] [--warmup S]"
                            + " [--client socket|jdk] [--server both|jetty|jdk] [--no-reference]");
                    System.exit(2);
                }
            }
        }
        if (!kind.equals("socket") && !kind.equals("jdk")) {
            System.err.println("bin/bench service: --client is socket or jdk");
            System.exit(2);
        }
        if (!List.of("both", "jetty", "jdk").contains(servers)) {
            System.err.println("bin/bench service: --server is both, jetty or jdk");
            System.exit(2);
        }
        boolean withJetty = !servers.equals("jdk");
        boolean withJdk = !servers.equals("jetty");
        try (GoalManagerImpl jettyGm = goalManager(); GoalManagerImpl jdkGm = goalManager();
             AgentService service = withJetty ? AgentService.start(jettyGm,
                     ServiceConfig.builder().port(0).accessLog(false).build()) : null;
             JdkGoalApi jdk = withJdk ? new JdkGoalApi(jdkGm) : null) {
            System.out.printf(Locale.ROOT, "service: %d clients (%s), %.0f s warm-up, %d rounds of %.0f s per figure, %d cores;"
                            + " Jetty %s, JDK server (bench/JdkGoalApi) %s%n", clients, kind, warmup, rounds, seconds,
                    Runtime.getRuntime().availableProcessors(), service == null ? "-" : service.getUrl(),
                    jdk == null ? "-" : "http://127.0.0.1:" + jdk.port());
            List<String> names = new ArrayList<>();
            List<Integer> ports = new ArrayList<>();
            if (service != null) {
                names.add("service");
                ports.add(service.getPort());
            }
            if (jdk != null) {
                names.add("service.jdk");
                ports.add(jdk.port());
            }
            for (int v = 0; v < names.size(); v++) {
                run(ports.get(v), kind, clients, warmup, false);
                run(ports.get(v), kind, clients, warmup / 2, true);
            }
            // rounds alternate the servers (and which goes first), so that the machine's load, which
            // changes by the second here, falls on both alike
            List<List<Result>> flow = new ArrayList<>();
            List<List<Result>> one = new ArrayList<>();
            for (int v = 0; v < names.size(); v++) {
                flow.add(new ArrayList<>());
                one.add(new ArrayList<>());
            }
            for (int round = 0; round < rounds; round++) {
                for (int i = 0; i < names.size(); i++) {
                    int v = (round + i) % names.size();
                    // the flow of the API's reference: submit, then long-poll the goal
                    flow.get(v).add(run(ports.get(v), kind, clients, seconds, false));
                    // the same with POST /goals?wait=: one round trip per goal
                    one.get(v).add(run(ports.get(v), kind, clients, seconds, true));
                }
            }
            double[] flowRate = new double[names.size()];
            double[] oneRate = new double[names.size()];
            for (int v = 0; v < names.size(); v++) {
                flowRate[v] = report(names.get(v), flow.get(v), v == 0 && service != null);
                oneRate[v] = report(names.get(v) + ".submit_wait", one.get(v), false);
            }
            if (names.size() == 2) {
                System.out.printf(Locale.ROOT, "service.ratio_vs_jdk: %.2f (goals/s on Jetty over the JDK server's, POST then"
                        + " long poll; above 1: Jetty is faster)%n", flowRate[0] / flowRate[1]);
                System.out.printf(Locale.ROOT, "service.submit_wait.ratio_vs_jdk: %.2f (the same for POST /goals?wait=)%n",
                        oneRate[0] / oneRate[1]);
            }
            if (reference) {
                References.goalsInProcess(withJetty ? jettyGm : jdkGm, clients, 5);
            }
        }
        if (reference) {
            References.bareJetty(clients, 5);
            References.bareHttp(clients, 5);
        }
    }

    private static GoalManagerImpl goalManager() {
        GoalManagerImpl gm = GoalManagerImpl.builder().build();
        LoadResult r = gm.loadScriptText(SCRIPT, "bench.asl");
        if (!r.ok()) {
            gm.close();
            throw new IllegalStateException("bench script: " + r.problems());
        }
        return gm;
    }

    private static Client client(int port, String kind) throws IOException {
        ObjectMapper json = new ObjectMapper();
        if (kind.equals("socket")) {
            BenchHttp http = new BenchHttp("127.0.0.1", port);
            return new Client() {
                @Override
                public long submit() throws IOException {
                    BenchHttp.Answer a = http.post("/goals", SUBMIT);
                    if (a.status() != 201) {
                        throw new IOException("submit: " + a.status() + " " + a.text());
                    }
                    return json.readTree(a.body()).get("id").asLong();
                }

                @Override
                public String poll(long id) throws IOException {
                    return json.readTree(http.get("/goals/" + id + "?wait=10000").body()).get("status").asText();
                }

                @Override
                public String submitAndWait() throws IOException {
                    BenchHttp.Answer a = http.post("/goals?wait=10000", SUBMIT);
                    if (a.status() != 201) {
                        throw new IOException("submit: " + a.status() + " " + a.text());
                    }
                    return json.readTree(a.body()).get("status").asText();
                }

                @Override
                public void close() throws IOException {
                    http.close();
                }
            };
        }
        String base = "http://127.0.0.1:" + port;
        HttpClient http = HttpClient.newBuilder().version(HttpClient.Version.HTTP_1_1)
                .connectTimeout(Duration.ofSeconds(5)).build();
        HttpRequest submit = HttpRequest.newBuilder(URI.create(base + "/goals")).header("Content-Type", "application/json")
                .POST(HttpRequest.BodyPublishers.ofByteArray(SUBMIT)).build();
        HttpRequest submitWait = HttpRequest.newBuilder(URI.create(base + "/goals?wait=10000"))
                .header("Content-Type", "application/json").POST(HttpRequest.BodyPublishers.ofByteArray(SUBMIT)).build();
        return new Client() {
            @Override
            public long submit() throws IOException, InterruptedException {
                HttpResponse<byte[]> s = http.send(submit, HttpResponse.BodyHandlers.ofByteArray());
                if (s.statusCode() != 201) {
                    throw new IOException("submit: " + s.statusCode());
                }
                return json.readTree(s.body()).get("id").asLong();
            }

            @Override
            public String poll(long id) throws IOException, InterruptedException {
                HttpRequest poll = HttpRequest.newBuilder(URI.create(base + "/goals/" + id + "?wait=10000")).build();
                JsonNode g = json.readTree(http.send(poll, HttpResponse.BodyHandlers.ofByteArray()).body());
                return g.get("status").asText();
            }

            @Override
            public String submitAndWait() throws IOException, InterruptedException {
                HttpResponse<byte[]> s = http.send(submitWait, HttpResponse.BodyHandlers.ofByteArray());
                if (s.statusCode() != 201) {
                    throw new IOException("submit: " + s.statusCode());
                }
                return json.readTree(s.body()).get("status").asText();
            }

            @Override
            public void close() {
            }
        };
    }

    private static Result run(int port, String kind, int clients, double seconds, boolean oneRequest) throws Exception {
        AtomicBoolean stop = new AtomicBoolean();
        AtomicLong errors = new AtomicLong();
        List<long[]> latencies = new ArrayList<>();
        int[] counts = new int[clients];
        CountDownLatch go = new CountDownLatch(1);
        List<Thread> threads = new ArrayList<>();
        for (int c = 0; c < clients; c++) {
            long[] lat = new long[1 << 20];
            latencies.add(lat);
            int me = c;
            Client client = client(port, kind); // one client = one connection, as a controller or UI holds it
            Thread t = new Thread(() -> {
                try (client) {
                    go.await();
                    while (!stop.get()) {
                        long t0 = System.nanoTime();
                        String status;
                        if (oneRequest) {
                            status = client.submitAndWait();
                        } else {
                            long id = client.submit();
                            do {
                                status = client.poll(id);
                            } while (status.equals("PENDING") || status.equals("ACTIVE"));
                        }
                        long dt = System.nanoTime() - t0;
                        if (!status.equals("SUCCEEDED")) {
                            errors.incrementAndGet();
                            continue;
                        }
                        if (counts[me] < lat.length) {
                            lat[counts[me]] = dt;
                        }
                        counts[me]++;
                    }
                } catch (IOException e) {
                    errors.incrementAndGet();
                    System.err.println("bench client " + me + ": " + e);
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            }, "bench-client-" + c);
            threads.add(t);
            t.start();
        }
        long t0 = System.nanoTime();
        go.countDown();
        Thread.sleep((long) (seconds * 1000));
        stop.set(true);
        double elapsed = (System.nanoTime() - t0) / 1e9;
        for (Thread t : threads) {
            t.join(15_000);
        }
        long total = 0;
        int kept = 0;
        for (int c = 0; c < clients; c++) {
            total += counts[c];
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
        return new Result(total, elapsed, all, errors.get());
    }

    /**
     * Prints a figure measured in several rounds: goals/s, the latency median and p99 are the medians of
     * the rounds' figures. Returns the goals/s.
     */
    private static double report(String name, List<Result> rounds, boolean ratios) {
        int n = rounds.size();
        double[] gpsR = new double[n];
        double[] medR = new double[n];
        double[] p99R = new double[n];
        long goals = 0;
        long errors = 0;
        double time = 0;
        for (int i = 0; i < n; i++) {
            Result r = rounds.get(i);
            gpsR[i] = r.perSecond();
            medR[i] = percentile(r.latencyNanos(), 0.50) / 1e6;
            p99R[i] = percentile(r.latencyNanos(), 0.99) / 1e6;
            goals += r.goals();
            errors += r.errors();
            time += r.seconds();
        }
        String each = Arrays.toString(Arrays.stream(gpsR).map(Math::round).toArray());
        double gps = Report.median(gpsR);
        double median = Report.median(medR);
        double p99 = Report.median(p99R);
        System.out.printf(Locale.ROOT, "%s.goals: %d goals in %.1f s (%d rounds: %s goals/s), %d errors%n", name, goals, time, n,
                each, errors);
        System.out.printf(Locale.ROOT, "%s.goals_per_second: %.0f goals/s%n", name, gps);
        System.out.printf(Locale.ROOT, "%s.latency_median: %.2f ms%n", name, median);
        System.out.printf(Locale.ROOT, "%s.latency_p99: %.2f ms%n", name, p99);
        if (ratios) {
            System.out.printf(Locale.ROOT, "%s.ratio_vs_target_throughput: %.2f (target >= %.0f goals/s; 1 or more meets it)%n",
                    name, gps / TARGET_GOALS_PER_SECOND, TARGET_GOALS_PER_SECOND);
            System.out.printf(Locale.ROOT, "%s.ratio_vs_target_latency: %.2f (target median <= %.0f ms; 1 or more meets it)%n",
                    name, median == 0 ? 0 : TARGET_MEDIAN_MS / median, TARGET_MEDIAN_MS);
        }
        return gps;
    }

    static double percentile(long[] sorted, double p) {
        if (sorted.length == 0) {
            return 0;
        }
        int i = (int) Math.min(sorted.length - 1, Math.max(0, Math.ceil(p * sorted.length) - 1));
        return sorted[i];
    }
}
