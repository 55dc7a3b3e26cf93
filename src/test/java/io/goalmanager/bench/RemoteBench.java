package io.goalmanager.bench;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.annotations.Action;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.goal.GoalStatus;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicLong;

/**
 * {@code bin/bench remote}: a primitive of a component in a second JVM on loopback (attached over
 * gRPC with {@code RemoteComponent}), against the same primitive registered in the Goal Manager's
 * process, in the same run. Figures: the round trip of a goal that makes one call of it (submit to
 * end, one goal at a time; target median at most 200 us), calls per second with 16 goals at a time
 * (target at least 10,000/s), and the cost of one call inside a script's loop. Each side is
 * warmed up first ({@code -Dbench.remote.warmup=SECONDS}, default 30; {@code -Dbench.remote.seconds}
 * per measurement, default 5).
 */
public final class RemoteBench implements Bench.Benchmark {
    private static final Symbol SELF = new Symbol("self");
    private static final String LOOP = String.join("\n",
            "() = loop(int ?n) {",
            "  for (!i = 0; !i lt ?n; !i ++) {",
            "    act:echo(!i);",
            "  }",
            "}");

    /** The primitive measured: as small as a call can be, so that what is measured is the call. */
    public static final class Echo {
        @Action
        public int echo(int n) {
            return n;
        }
    }

    RemoteBench() {
    }

    @Override
    public void run(Report report) throws Exception {
        double seconds = Double.parseDouble(System.getProperty("bench.remote.seconds", "5"));
        double warmup = Double.parseDouble(System.getProperty("bench.remote.warmup", "30"));
        try (GoalManagerImpl local = GoalManagerImpl.builder().planner("none").component(new Echo()).build();
             GoalManagerImpl remote = GoalManagerImpl.builder().planner("none").grpcPort(0).build()) {
            load(local);
            load(remote);
            Process child = startComponent(remote);
            try {
                double[] inProcess = measure(local, seconds, warmup);
                double[] overGrpc = measure(remote, seconds, warmup);
                report.line("remote.round_trip.median", overGrpc[0], "us");
                report.line("remote.round_trip.p99", overGrpc[1], "us");
                report.line("remote.round_trip.ratio_vs_target_200us", overGrpc[0] / 200.0, "x");
                report.line("remote.calls_per_second.16_goals", overGrpc[2], "calls/s");
                report.line("remote.calls_per_second.ratio_vs_target_10000", overGrpc[2] / 10_000.0, "x");
                report.line("remote.call_in_script_loop.mean", overGrpc[3], "us");
                report.line("remote.in_process.round_trip.median", inProcess[0], "us");
                report.line("remote.in_process.round_trip.p99", inProcess[1], "us");
                report.line("remote.in_process.calls_per_second.16_goals", inProcess[2], "calls/s");
                report.line("remote.in_process.call_in_script_loop.mean", inProcess[3], "us");
                report.line("remote.round_trip.ratio_vs_in_process", overGrpc[0] / inProcess[0], "x");
                report.line("remote.calls_per_second.ratio_vs_in_process", overGrpc[2] / inProcess[2], "x");
            } finally {
                child.destroy();
                child.waitFor();
            }
        }
    }

    private static void load(GoalManagerImpl gm) {
        if (!gm.loadScriptText(LOOP, "bench-remote.asl").ok()) {
            throw new IllegalStateException("bench script does not load");
        }
    }

    /** The component in a JVM of its own, with the flags users get (none). */
    private static Process startComponent(GoalManagerImpl gm) throws IOException, InterruptedException {
        Path err = Files.createTempFile("bench-remote-", ".err");
        err.toFile().deleteOnExit();
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        List<String> command = new ArrayList<>(List.of(java, "-cp", System.getProperty("java.class.path")));
        String logging = System.getProperty("log4j2.configurationFile");
        if (logging != null) {
            command.add("-Dlog4j2.configurationFile=" + logging); // bin/bench's: the command line's configuration
        }
        command.addAll(List.of("io.goalmanager.remote.RemoteComponent", "127.0.0.1:" + gm.getRemoteServer().getPort(),
                Echo.class.getName()));
        Process p = new ProcessBuilder(command)
                .redirectOutput(ProcessBuilder.Redirect.DISCARD).redirectError(err.toFile()).start();
        long deadline = System.nanoTime() + 60_000_000_000L;
        while (!gm.getActionDatabase().hasName("echo")) {
            if (!p.isAlive() || System.nanoTime() > deadline) {
                p.destroyForcibly();
                throw new IllegalStateException("the remote component did not attach: "
                        + Files.readString(err, StandardCharsets.UTF_8));
            }
            Thread.sleep(10);
        }
        return p;
    }

    /**
     * {median us, p99 us, calls/s with 16 goals, us per call in a loop}, after {@code warmup}
     * seconds of calls: the component's JVM needs that long (more on a loaded machine) before its
     * JIT has compiled gRPC's and Netty's paths; measured without it, the first seconds run at a
     * third of the rate.
     */
    private static double[] measure(GoalManagerImpl gm, double seconds, double warmup) throws InterruptedException {
        throughput(gm, 16, warmup * 0.8);
        roundTrips(gm, warmup * 0.2);
        double[] rt = roundTrips(gm, seconds);
        double rate = throughput(gm, 16, seconds);
        loopCall(gm, 2_000);
        double loop = loopCall(gm, 20_000);
        return new double[] {rt[0], rt[1], rate, loop};
    }

    /** One goal at a time for {@code seconds}: submit, wait for its end; {median, p99} in us. */
    private static double[] roundTrips(GoalManagerImpl gm, double seconds) {
        List<Double> samples = new ArrayList<>();
        long end = System.nanoTime() + (long) (seconds * 1e9);
        int i = 0;
        while (System.nanoTime() < end) {
            Predicate goal = new Predicate("echo", SELF, new Symbol(String.valueOf(i++ & 1023)));
            long t0 = System.nanoTime();
            long id = gm.submitGoal(goal);
            GoalStatus s = gm.joinOnGoal(id, 10_000);
            long t = System.nanoTime() - t0;
            if (s != GoalStatus.SUCCEEDED) {
                throw new IllegalStateException("goal " + goal + " ended " + s);
            }
            samples.add(t / 1e3);
        }
        double[] a = samples.stream().mapToDouble(Double::doubleValue).toArray();
        double median = Report.median(a); // sorts a
        return new double[] {median, a[(int) Math.min(a.length - 1, Math.floor(a.length * 0.99))]};
    }

    /** Calls per second with {@code clients} goals at a time, each client submitting its next when one ends. */
    private static double throughput(GoalManagerImpl gm, int clients, double seconds) throws InterruptedException {
        AtomicBoolean stop = new AtomicBoolean();
        AtomicLong done = new AtomicLong();
        AtomicLong failed = new AtomicLong();
        List<Thread> threads = new ArrayList<>();
        for (int c = 0; c < clients; c++) {
            Predicate goal = new Predicate("echo", SELF, new Symbol(String.valueOf(c)));
            Thread t = new Thread(() -> {
                while (!stop.get()) {
                    if (gm.joinOnGoal(gm.submitGoal(goal), 10_000) == GoalStatus.SUCCEEDED) {
                        done.incrementAndGet();
                    } else {
                        failed.incrementAndGet();
                    }
                }
            }, "bench-remote-client-" + c);
            threads.add(t);
        }
        long t0 = System.nanoTime();
        threads.forEach(Thread::start);
        Thread.sleep((long) (seconds * 1000));
        stop.set(true);
        long n = done.get();
        double elapsed = (System.nanoTime() - t0) / 1e9;
        for (Thread t : threads) {
            t.join(20_000);
        }
        if (failed.get() > 0) {
            throw new IllegalStateException(failed.get() + " goals did not succeed");
        }
        return n / elapsed;
    }

    /** Microseconds per {@code act:echo} call in a script looping {@code n} times (one goal). */
    private static double loopCall(GoalManagerImpl gm, int n) {
        long t0 = System.nanoTime();
        long id = gm.submitGoal(new Predicate("loop", SELF, new Symbol(String.valueOf(n))));
        if (gm.joinOnGoal(id, 120_000) != GoalStatus.SUCCEEDED) {
            throw new IllegalStateException("the loop goal failed: " + gm.getGoal(id).getFailCondition());
        }
        return (System.nanoTime() - t0) / 1e3 / n;
    }
}
