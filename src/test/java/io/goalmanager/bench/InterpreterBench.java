package io.goalmanager.bench;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.goal.GoalStatus;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.lang.reflect.Method;
import java.util.HashMap;
import java.util.Map;

/**
 * {@code bin/bench interpreter}: a 1,000,000-iteration ASL {@code for} loop with one {@code op:+}
 * per iteration, against the same loop in Java calling the operator reflectively, in the same run.
 * Targets (default JVM flags): at most 25 ns per iteration, and within 5x of the reflective Java loop.
 */
public final class InterpreterBench implements Bench.Benchmark {
    private static final String SCRIPT = String.join("\n",
            "() = count(int ?n) {",
            "  java.lang.Double !sum = 0.0;",
            "  for (!i = 0; !i lt ?n; !i ++) {",
            "    !sum = op:+(!sum, !i);",
            "  }",
            "}");

    private static final ThreadMXBean THREADS = ManagementFactory.getThreadMXBean();

    InterpreterBench() {
    }

    @Override
    public void run(Report report) throws Exception {
        measure(report, new String[0]);
    }

    /** Runs it alone: {@code [iterations-or-goals [runs [sleepers]]]}. */
    public static void main(String[] args) throws Exception {
        measure(new Report(System.out), args);
    }

    // page faults per loop iteration below which the heap counts as touched (a fresh 4 KB page per
    // 100 iterations of 40 bytes each would be 0.01)
    private static final double SETTLED_FAULTS = 0.0002;

    static void measure(Report report, String[] args) throws Exception {
        int n = args.length > 0 ? Integer.parseInt(args[0]) : 1_000_000;
        int runs = args.length > 1 ? Integer.parseInt(args[1]) : 7;
        try (GoalManagerImpl gm = GoalManagerImpl.builder().build()) {
            if (!gm.loadScriptText(SCRIPT, "bench.asl").ok()) {
                throw new IllegalStateException("bench script does not load");
            }
            for (int i = 0; i < 3; i++) {
                // warm-up, both loops: the reflective one compiled too before it is timed
                runAsl(gm, n);
                runJava(n);
            }
            settle(report, gm, n);
            double[] asl = new double[runs];
            double[] java = new double[runs];
            double[] aslCpu = new double[runs];
            double[] javaCpu = new double[runs];
            double[] aslThread = new double[runs];
            double[] javaThread = new double[runs];
            double[] aslBytes = new double[runs];
            double[] javaBytes = new double[runs];
            long faults0 = Allocation.minorFaults();
            for (int r = 0; r < runs; r++) {
                // alternate which goes first, so that a change of load falls on both alike
                for (int k = 0; k < 2; k++) {
                    long c0 = Allocation.processCpuNanos();
                    long b0 = Allocation.total();
                    if ((k == 0) == (r % 2 == 0)) {
                        Map<Long, Long> before = threadCpu();
                        asl[r] = runAsl(gm, n) / n;
                        aslThread[r] = busiestOther(before, threadCpu()) / (double) n;
                        aslCpu[r] = (Allocation.processCpuNanos() - c0) / (double) n;
                        aslBytes[r] = (Allocation.total() - b0) / (double) n;
                    } else {
                        long t0 = THREADS.getCurrentThreadCpuTime();
                        java[r] = runJava(n) / n;
                        javaThread[r] = (THREADS.getCurrentThreadCpuTime() - t0) / (double) n;
                        javaCpu[r] = (Allocation.processCpuNanos() - c0) / (double) n;
                        javaBytes[r] = (Allocation.total() - b0) / (double) n;
                    }
                }
            }
            double faults = (Allocation.minorFaults() - faults0) / (2.0 * n * runs);
            double a = Report.median(asl);
            double j = Report.median(java);
            double ac = Report.median(aslCpu);
            double jc = Report.median(javaCpu);
            double at = Report.median(aslThread);
            double jt = Report.median(javaThread);
            report.line("interpreter.for_loop_op_plus.ns_per_iteration", a, "ns");
            report.line("interpreter.for_loop_op_plus.iterations_per_second", 1e9 / a, "it/s");
            // the kernel's first touches of heap pages during the timed rounds (both loops): ~0 once settled
            report.line("interpreter.page_faults_per_iteration", faults, "faults");
            report.line("interpreter.java_reflective_loop.ns_per_iteration", j, "ns");
            report.line("interpreter.ratio_vs_java_reflective", a / j, "x");
            report.line("interpreter.ratio_vs_target_25ns", a / 25.0, "x");
            // the process's CPU time per iteration (JIT and GC threads included): less moved by the load
            report.line("interpreter.for_loop_op_plus.cpu_ns_per_iteration", ac, "ns");
            report.line("interpreter.java_reflective_loop.cpu_ns_per_iteration", jc, "ns");
            report.line("interpreter.cpu_ratio_vs_java_reflective", ac / jc, "x");
            // the CPU time of the thread that ran the loop alone, counted in ns, not in the process's 10 ms steps
            report.line("interpreter.for_loop_op_plus.thread_cpu_ns_per_iteration", at, "ns");
            report.line("interpreter.java_reflective_loop.thread_cpu_ns_per_iteration", jt, "ns");
            report.line("interpreter.thread_cpu_ratio_vs_java_reflective", at / jt, "x");
            report.line("interpreter.for_loop_op_plus.bytes_per_iteration", Report.median(aslBytes), "B");
            report.line("interpreter.java_reflective_loop.bytes_per_iteration", Report.median(javaBytes), "B");
            report.line("interpreter.ratio_vs_target_200ns", a / 200.0, "x");
            report.line("interpreter.ratio_vs_jason_530ns", a / 530.0, "x");
        }
    }

    /** CPU time so far of every live thread, by id. */
    private static Map<Long, Long> threadCpu() {
        Map<Long, Long> out = new HashMap<>();
        for (long id : THREADS.getAllThreadIds()) {
            out.put(id, THREADS.getThreadCpuTime(id));
        }
        return out;
    }

    /**
     * The CPU time the busiest thread other than this one used between two readings: the goal's
     * thread (on virtual threads, its carrier; the goal stays on one when nothing else runs).
     */
    private static long busiestOther(Map<Long, Long> before, Map<Long, Long> after) {
        long me = Thread.currentThread().getId();
        long best = 0;
        for (Map.Entry<Long, Long> e : after.entrySet()) {
            Long b = before.get(e.getKey());
            if (e.getKey() != me && b != null && b >= 0 && e.getValue() >= 0) {
                best = Math.max(best, e.getValue() - b);
            }
        }
        return best;
    }

    /** Nanoseconds for one goal running the loop n times. */
    private static double runAsl(GoalManagerImpl gm, int n) {
        long t0 = System.nanoTime();
        long id = gm.submitGoal("count(self," + n + ")");
        if (gm.joinOnGoal(id, 600_000) != GoalStatus.SUCCEEDED) {
            throw new IllegalStateException("bench goal did not succeed: " + gm.getGoals());
        }
        return System.nanoTime() - t0;
    }

    /**
     * More warm-up rounds until a round of both loops faults (almost) no page in: under G1 with no heap
     * flags the first rounds allocate into heap regions the process has never touched, and the
     * kernel's first touch of each page made both loops 5x-25x slower in about half of the JVMs
     * (with {@code -XX:+AlwaysPreTouch} every JVM was fast). A service that has run a while has
     * touched its heap; so are these rounds.
     */
    private static void settle(Report report, GoalManagerImpl gm, int n) throws Exception {
        long start = System.nanoTime();
        int rounds = 0;
        int quiet = 0; // rounds in a row below the mark: a collector that resizes its young generation
                       // (the parallel one does) touches new pages again after a quiet round or two
        double perIteration;
        do {
            long f0 = Allocation.minorFaults();
            runAsl(gm, n);
            runJava(n);
            perIteration = (Allocation.minorFaults() - f0) / (2.0 * n);
            quiet = perIteration < SETTLED_FAULTS ? quiet + 1 : 0;
            rounds++;
        } while (quiet < 5 && rounds < 80 && System.nanoTime() - start < 60e9);
        report.note(String.format(java.util.Locale.ROOT,
                "interpreter: settled after %d more warm-up rounds in %.1f s (last round %.5f page faults per iteration)",
                rounds, (System.nanoTime() - start) / 1e9, perIteration));
    }

    private static double runJava(int n) throws Exception {
        Method plus = InterpreterBench.class.getDeclaredMethod("plus", Number.class, Number.class);
        Object sum = 0.0;
        long t0 = System.nanoTime();
        for (int i = 0; i < n; i++) {
            sum = plus.invoke(null, sum, i);
        }
        long t = System.nanoTime() - t0;
        if (((Double) sum) < 0) {
            System.out.println(sum);
        }
        return t;
    }

    /** The same computation as {@code op:+}: two numbers to a double. */
    static Object plus(Number a, Number b) {
        return a.doubleValue() + b.doubleValue();
    }
}
