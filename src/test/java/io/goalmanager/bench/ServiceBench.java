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
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Locale;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicLong;

/**
 * Benchmark {@code service}: the HTTP API in-process on loopback; concurrent clients each submit a
 * one-step goal ({@code POST /goals}) and long-poll it ({@code GET /goals/{id}?wait=}) until it
 * SUCCEEDED, again and again. Prints goals per second and the submit-to-SUCCEEDED latency, against
 * the targets (20,000 goals/s, 2 ms median); then the same with {@code POST /goals?wait=} (one round
 * trip per goal, target 30,000 goals/s) as {@code service.submit_wait.*}.
 *
 * <pre>
 * ServiceBench [--clients 16] [--rounds 3] [--seconds 4] [--warmup 5] [--client nio|socket|jdk]
 *              [--server all|jetty|service|bare] [--flow both|two|one] [--no-reference]
 * </pre>
 *
 * <p>The baseline is {@link BareJetty}: Jetty configured like the service with a handler that answers
 * a fixed ended goal at once, driven by the same clients through the same two flows
 * ({@code service.bare_jetty.*}, and {@code service.ratio_vs_bare_jetty}). Its goals/s over the
 * targets ({@code service.bare_jetty.ratio_vs_target_throughput} over 20,000 and
 * {@code service.bare_jetty.submit_wait.ratio_vs_target_throughput} over 30,000) say whether the
 * machine could reach the absolute targets in that run: the empty handler is the ceiling of any
 * service on stock Jetty with these clients (the service's connections skip the reads that find
 * nothing, so it can pass it), so a figure below 1 means no service on stock Jetty could have met
 * the target then. {@code --server service} or {@code bare} measures one alone and
 * {@code --flow two} or {@code one} one flow alone (for a profile). The service is also measured
 * beside {@link JdkGoalApi}, the same two requests on the JDK's HTTP server as the service ran before
 * ({@code service.jdk.*}, {@code service.ratio_vs_jdk}). Each server has a Goal Manager of its own;
 * rounds alternate the servers (and which goes first), each figure is the median of the rounds.
 * Reference figures follow (skip them with {@code --no-reference}): the same goals submitted
 * in-process without HTTP, and the JDK server with an empty handler.
 *
 * <p>{@code --client nio} (the default, {@link NioLoad}) drives every client's keep-alive connection
 * from one thread, as wrk does; {@code socket} is a thread per client on a minimal blocking client,
 * {@code jdk} a thread per client on the JDK's {@code java.net.http.HttpClient}. Clients run in the
 * same process as the server and share its two cores, so a heavier client lowers the figures. The
 * access log is off (one line per request would measure the console).
 */
public final class ServiceBench {
    static final double TARGET_GOALS_PER_SECOND = 20_000;
    static final double TARGET_ONE_REQUEST_GOALS_PER_SECOND = 30_000;
    static final double TARGET_MEDIAN_MS = 2;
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
    record Result(long goals, double seconds, long[] latencyNanos, long errors, double cpuMicrosPerGoal,
                  Map<String, double[]> split) {
        Result(long goals, double seconds, long[] latencyNanos, long errors) {
            this(goals, seconds, latencyNanos, errors, Double.NaN, Map.of());
        }

        double perSecond() {
            return goals / seconds;
        }

        Result withCpu(double micros, Map<String, double[]> split) {
            return new Result(goals, seconds, latencyNanos, errors, micros, split);
        }
    }

    /** CPU time of this process (server and clients, all threads), ns; -1 when the JVM does not say. */
    static long processCpuNanos() {
        if (java.lang.management.ManagementFactory.getOperatingSystemMXBean()
                instanceof com.sun.management.OperatingSystemMXBean os) {
            return os.getProcessCpuTime();
        }
        return -1;
    }

    public static void main(String[] args) throws Exception {
        int clients = 16;
        double seconds = 4;
        int rounds = 3;
        double warmup = 5;
        String kind = "nio";
        String servers = "all";
        boolean reference = true;
        String flows = "both";
        for (int i = 0; i < args.length; i++) {
            switch (args[i]) {
                case "--no-reference" -> reference = false;
                case "--clients" -> clients = Integer.parseInt(args[++i]);
                case "--seconds" -> seconds = Double.parseDouble(args[++i]);
                case "--rounds" -> rounds = Integer.parseInt(args[++i]);
                case "--warmup" -> warmup = Double.parseDouble(args[++i]);
                case "--client" -> kind = args[++i];
                case "--server" -> servers = args[++i];
                case "--flow" -> flows = args[++i];
                default -> {
                    System.err.println("usage: bin/bench service [--clients N] [--rounds R] [--seconds S] [--warmup S]"
                            + " [--client nio|socket|jdk] [--server all|jetty|service] [--flow both|two|one] [--no-reference]");
                    System.exit(2);
                }
            }
        }
        if (!List.of("nio", "socket", "jdk").contains(kind)) {
            System.err.println("bin/bench service: --client is nio, socket or jdk");
            System.exit(2);
        }
        if (!List.of("all", "jetty", "service", "bare").contains(servers)) {
            System.err.println("bin/bench service: --server is all (with the JDK server), jetty (the service and bare"
                    + " Jetty), service or bare (one alone: for a profile)");
            System.exit(2);
        }
        if (!List.of("both", "two", "one").contains(flows)) {
            System.err.println("bin/bench service: --flow is both, two (POST, then long poll) or one (POST ?wait)");
            System.exit(2);
        }
        boolean twoFlow = !flows.equals("one");
        boolean oneFlow = !flows.equals("two");
        boolean withJdk = servers.equals("all");
        try (GoalManagerImpl jettyGm = goalManager(); GoalManagerImpl jdkGm = goalManager();
             AgentService service = AgentService.start(jettyGm, ServiceConfig.builder().port(0).accessLog(false).build());
             BareJetty bare = new BareJetty();
             JdkGoalApi jdk = withJdk ? new JdkGoalApi(jdkGm) : null) {
            System.out.printf(Locale.ROOT, "service: %d clients (%s), %.0f s warm-up, %d rounds of %.0f s per figure, %d cores, %s;"
                            + " Jetty %s, bare Jetty http://127.0.0.1:%d, JDK server (bench/JdkGoalApi) %s%n", clients, kind, warmup,
                    rounds, seconds, Runtime.getRuntime().availableProcessors(), jvmFlags(), service.getUrl(), bare.port(),
                    jdk == null ? "-" : "http://127.0.0.1:" + jdk.port());
            boolean bareAlone = servers.equals("bare");
            List<String> names = new ArrayList<>(bareAlone ? List.of() : List.of("service"));
            List<Integer> ports = new ArrayList<>(bareAlone ? List.of() : List.of(service.getPort()));
            boolean alone = servers.equals("service") || bareAlone;
            if (!servers.equals("service")) {
                names.add("service.bare_jetty");
                ports.add(bare.port());
            }
            if (jdk != null) {
                names.add("service.jdk");
                ports.add(jdk.port());
            }
            for (int v = 0; v < names.size(); v++) {
                if (twoFlow) {
                    run(ports.get(v), kind, clients, warmup, false);
                }
                if (oneFlow) {
                    run(ports.get(v), kind, clients, twoFlow ? warmup / 2 : warmup, true);
                }
            }
            // rounds alternate the servers (and which goes first), so that the machine's load, which
            // changes by the second here, falls on all alike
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
                    if (twoFlow) {
                        flow.get(v).add(run(ports.get(v), kind, clients, seconds, false));
                    }
                    // the same with POST /goals?wait=: one round trip per goal
                    if (oneFlow) {
                        one.get(v).add(run(ports.get(v), kind, clients, seconds, true));
                    }
                }
            }
            double[] flowRate = new double[names.size()];
            double[] oneRate = new double[names.size()];
            double[] flowMedian = new double[names.size()];
            double[] oneMedian = new double[names.size()];
            for (int v = 0; v < names.size(); v++) {
                if (twoFlow) {
                    double[] f = report(names.get(v), flow.get(v));
                    flowRate[v] = f[0];
                    flowMedian[v] = f[1];
                }
                if (oneFlow) {
                    double[] o = report(names.get(v) + ".submit_wait", one.get(v));
                    oneRate[v] = o[0];
                    oneMedian[v] = o[1];
                }
            }
            if (bareAlone) {
                return;
            }
            if (twoFlow) {
                targets("service", flowRate[0], flowMedian[0], TARGET_GOALS_PER_SECOND);
            }
            if (oneFlow) {
                targets("service.submit_wait", oneRate[0], oneMedian[0], TARGET_ONE_REQUEST_GOALS_PER_SECOND);
            }
            if (alone) {
                return;
            }
            if (twoFlow) {
                System.out.printf(Locale.ROOT, "service.ratio_vs_bare_jetty: %.2f (goals/s of the service over the empty handler's,"
                        + " POST then long poll, same clients; 1 would be the server's whole capacity)%n", flowRate[0] / flowRate[1]);
            }
            if (oneFlow) {
                System.out.printf(Locale.ROOT, "service.submit_wait.ratio_vs_bare_jetty: %.2f (the same for POST /goals?wait=)%n",
                        oneRate[0] / oneRate[1]);
            }
            // whether this machine, in this run, could reach the absolute targets at all: the empty handler
            // is the ceiling of any service on stock Jetty with these clients, so below 1 the target was out of its reach
            if (twoFlow) {
                System.out.printf(Locale.ROOT, "service.bare_jetty.ratio_vs_target_throughput: %.2f (the empty handler's goals/s,"
                        + " POST then long poll, over the target %.0f: below 1 no service on stock Jetty could meet it in this run)%n",
                        flowRate[1] / TARGET_GOALS_PER_SECOND, TARGET_GOALS_PER_SECOND);
            }
            if (oneFlow) {
                System.out.printf(Locale.ROOT, "service.bare_jetty.submit_wait.ratio_vs_target_throughput: %.2f (the same for"
                        + " POST /goals?wait=, over the target %.0f)%n", oneRate[1] / TARGET_ONE_REQUEST_GOALS_PER_SECOND,
                        TARGET_ONE_REQUEST_GOALS_PER_SECOND);
            }
            if (!twoFlow || !oneFlow) {
                return;
            }
            if (jdk != null) {
                System.out.printf(Locale.ROOT, "service.ratio_vs_jdk: %.2f (goals/s on Jetty over the JDK server's, POST then"
                        + " long poll; above 1: Jetty is faster)%n", flowRate[0] / flowRate[2]);
                System.out.printf(Locale.ROOT, "service.submit_wait.ratio_vs_jdk: %.2f (the same for POST /goals?wait=)%n",
                        oneRate[0] / oneRate[2]);
            }
            if (reference) {
                References.goalsInProcess(jettyGm, clients, 5);
            }
        }
        if (reference) {
            References.bareHttp(clients, 5);
        }
    }

    /** The collector and heap flags of this JVM, for the first line. */
    private static String jvmFlags() {
        List<String> flags = new ArrayList<>();
        for (String a : java.lang.management.ManagementFactory.getRuntimeMXBean().getInputArguments()) {
            if (a.startsWith("-XX:+Use") || a.startsWith("-Xm")) {
                flags.add(a);
            }
        }
        return "JDK " + Runtime.version().feature() + (flags.isEmpty() ? ", default JVM flags" : ", " + String.join(" ", flags));
    }

    private static void targets(String name, double gps, double median, double target) {
        System.out.printf(Locale.ROOT, "%s.ratio_vs_target_throughput: %.2f (target >= %.0f goals/s; 1 or more meets it)%n",
                name, gps / target, target);
        System.out.printf(Locale.ROOT, "%s.ratio_vs_target_latency: %.2f (target median <= %.0f ms; 1 or more meets it)%n",
                name, median == 0 ? 0 : TARGET_MEDIAN_MS / median, TARGET_MEDIAN_MS);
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

    /** One timed run, with the process's CPU time per goal (less moved by the neighbours' load than goals/s). */
    private static Result run(int port, String kind, int clients, double seconds, boolean oneRequest) throws Exception {
        long cpu0 = processCpuNanos();
        CpuSplit split = CpuSplit.start();
        Result r = runClients(port, kind, clients, seconds, oneRequest);
        long cpu1 = processCpuNanos();
        return cpu0 < 0 || r.goals() == 0 ? r : r.withCpu((cpu1 - cpu0) / 1e3 / r.goals(), split.perGoal(r.goals()));
    }

    private static Result runClients(int port, String kind, int clients, double seconds, boolean oneRequest) throws Exception {
        if (kind.equals("nio")) {
            return NioLoad.run(port, clients, seconds, oneRequest ? NioLoad.Flow.ONE_REQUEST : NioLoad.Flow.TWO_REQUESTS);
        }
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
     * the rounds' figures. Returns the goals/s and the latency median (ms).
     */
    private static double[] report(String name, List<Result> rounds) {
        int n = rounds.size();
        double[] gpsR = new double[n];
        double[] medR = new double[n];
        double[] p99R = new double[n];
        double[] cpuR = new double[n];
        long goals = 0;
        long errors = 0;
        double time = 0;
        for (int i = 0; i < n; i++) {
            Result r = rounds.get(i);
            gpsR[i] = r.perSecond();
            medR[i] = percentile(r.latencyNanos(), 0.50) / 1e6;
            p99R[i] = percentile(r.latencyNanos(), 0.99) / 1e6;
            cpuR[i] = r.cpuMicrosPerGoal();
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
        System.out.printf(Locale.ROOT, "%s.latency_median: %.3f ms%n", name, median);
        System.out.printf(Locale.ROOT, "%s.latency_p99: %.2f ms%n", name, p99);
        System.out.printf(Locale.ROOT, "%s.cpu_per_goal: %.1f us (CPU time of the whole process, clients included, per goal)%n",
                name, Report.median(cpuR));
        if (!rounds.get(0).split().isEmpty()) {
            Map<String, double[]> med = new LinkedHashMap<>();
            for (String k : CpuSplit.KINDS) {
                double[] cpu = new double[n];
                double[] bytes = new double[n];
                for (int i = 0; i < n; i++) {
                    double[] v = rounds.get(i).split().getOrDefault(k, new double[2]);
                    cpu[i] = v[0];
                    bytes[i] = v[1];
                }
                med.put(k, new double[] {Report.median(cpu), Report.median(bytes)});
            }
            System.out.printf(Locale.ROOT, "%s.cpu_split: %s (CPU time and bytes allocated per goal by the load generator's"
                    + " thread, the HTTP server's threads, the goal threads, the rest: collector, JIT)%n", name, CpuSplit.format(med));
        }
        return new double[] {gps, median};
    }

    static double percentile(long[] sorted, double p) {
        if (sorted.length == 0) {
            return 0;
        }
        int i = (int) Math.min(sorted.length - 1, Math.max(0, Math.ceil(p * sorted.length) - 1));
        return sorted[i];
    }
}
