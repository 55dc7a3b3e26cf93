package io.goalmanager.bench;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.execution.GoalThreads;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.goal.GoalInfo;
import io.goalmanager.goal.GoalStatus;

import java.io.IOException;
import java.lang.management.ManagementFactory;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

/**
 * {@code bin/bench goals}: 10,000 small goals (one precondition, one body step, one effect)
 * submitted at once, end to end, every status and effect checked, as text and as predicates,
 * beside Jason 3.2.1's many-goals scenario in the same run (targets: at least 300,000 goals/s as
 * text, and 3x Jason); bytes allocated per goal; and goals that each sleep 1 s at the same time
 * (2,000 on platform threads, 100,000 on virtual threads; target: all done within 3 s, memory
 * reported).
 */
public final class GoalsBench implements Bench.Benchmark {
    private static final String SCRIPT = String.join("\n",
            "() = tick(Symbol ?n) {",
            "  conditions : {",
            "    pre : ready(?actor);",
            "  }",
            "  effects : {",
            "    success : ticked(?n);",
            "  }",
            "  op:+(1, 1);",
            "}",
            "() = nap() {",
            "  op:sleep(1000);",
            "}");

    private static final Symbol SELF = new Symbol("self");
    /**
     * Jason's goals in flight at a time in its baseline: its fastest of the windows 1, 4, 10 and 100
     * tried here (it drops each ended intention by a linear search of the running ones, so a small
     * window is its best case; 100 cost it about half again as much CPU per goal).
     */
    static final int JASON_WINDOW = Integer.getInteger("bench.jasonWindow", 4);
    static final boolean TRACE = Boolean.getBoolean("bench.trace");

    GoalsBench() {
    }

    @Override
    public void run(Report report) throws Exception {
        measure(report, new String[0]);
    }

    /** Runs it alone: {@code [iterations-or-goals [runs [sleepers]]]}. */
    public static void main(String[] args) throws Exception {
        measure(new Report(System.out), args);
    }

    static void measure(Report report, String[] args) throws Exception {
        int goals = args.length > 0 ? Integer.parseInt(args[0]) : 10_000;
        int runs = args.length > 1 ? Integer.parseInt(args[1]) : 7;
        GoalThreads.Kind kind = GoalThreads.Kind.resolve(null);
        // on virtual threads the target is 100,000 sleepers at once; on a pool of platform threads 2,000
        int sleepers = args.length > 2 ? Integer.parseInt(args[2])
                : Integer.getInteger("bench.sleepers", kind == GoalThreads.Kind.VIRTUAL ? 100_000 : 2_000);
        report.note("goals: JDK " + Runtime.version() + ", " + kind + " goal threads, collector "
                + ManagementFactory.getGarbageCollectorMXBeans().get(0).getName()
                + ", max heap " + Runtime.getRuntime().maxMemory() / 1048576 + " MiB");
        boolean small = Boolean.parseBoolean(System.getProperty("bench.small", "true"));
        if (small) {
            smallGoals(report, goals, runs);
        }
        if (Boolean.parseBoolean(System.getProperty("bench.sleeping", "true"))) {
            if (!small) {
                // a JVM of the sleepers' own (bin/bench's pass on a JDK 21+): the code they run is
                // compiled first, as in a service that has run such goals before, by a first round of
                // as many (reported: a round of 2,000 left C2 compiling the goals' path inside the
                // timed round, a fifth of its CPU, and their frozen stacks 3x larger)
                warmUp(report, sleepers);
            }
            sleepingGoals(report, sleepers);
        }
    }

    /**
     * Our goals as text ({@code submitGoal(String)}, the headline) and as predicates, and Jason's
     * many-goals scenario, interleaved round by round so that the machine's load falls on all three
     * alike; medians of {@code runs} rounds after warm-up rounds.
     */
    private static void smallGoals(Report report, int goals, int runs) throws Exception {
        double[] text = new double[runs];
        double[] built = new double[runs];
        double[] jason = new double[runs];
        double[] jasonAll = new double[runs];
        boolean withJason = Boolean.parseBoolean(System.getProperty("bench.jason", "true"));
        double[] bytesText = new double[runs];
        double[] bytesBuilt = new double[runs];
        double[] bytesJason = new double[runs];
        double[] cpuText = new double[runs];
        double[] cpuJason = new double[runs];
        double[] jasonParsed = new double[runs];
        int kinds = TaskCpu.KINDS.length;
        // per round, the CPU time of the process's threads by kind (TaskCpu), in us per goal
        double[][] splitText = new double[kinds][runs];
        double[][] splitJason = new double[kinds][runs];
        double[] threadCpuText = new double[runs];
        double[] threadCpuJason = new double[runs];
        double[] bytesJasonParse = new double[runs];
        // warm-up rounds (all three kinds, interleaved): after 5 the JIT compilers were still at work
        // inside the measured rounds, a third to a half of ours and Jason's CPU per goal
        int warmUps = Integer.getInteger("bench.warmups", 20);
        for (int r = -warmUps; r < runs; r++) {
            // bytes and the process's CPU time: from the first submit to the last goal's end (what
            // the goals cost, not the Goal Manager's set-up, Jason's parsing or the checks afterwards)
            double[] t = smallGoals(goals, true);
            double[] b = smallGoals(goals, false);
            double[] j = withJason ? JasonBaseline.measure(goals, JASON_WINDOW)
                    : nans(5 + kinds);
            // Jason with every goal at once, as ours: quadratic there (see JasonBaseline), so one round only
            double jAll = withJason && r == 0 ? JasonBaseline.measure(goals, goals)[0] : Double.NaN;
            if (TRACE) {
                // -Dbench.trace=true: every round as a comment, to tell a JVM's steady speed from a round's
                System.out.printf("# goals: round %d: text %.0f goals/s, %.2f us submitting + %.2f us goal threads"
                        + " + %.2f us JIT per goal; jason %.0f goals/s%n", r, t[0], t[3] / 1e3 / goals,
                        t[4] / 1e3 / goals, t[5] / 1e3 / goals, j[0]);
            }
            if (r >= 0) {
                text[r] = t[0];
                built[r] = b[0];
                jason[r] = j[0];
                jasonAll[r] = jAll;
                cpuText[r] = t[2] / 1e3 / goals;
                cpuJason[r] = j[4] / 1e3 / goals;
                bytesText[r] = t[1] / goals;
                bytesBuilt[r] = b[1] / goals;
                bytesJason[r] = j[1] / goals;
                // Jason with its goals parsed from text inside the window, as ours from text are
                jasonParsed[r] = goals / (goals / j[0] + j[2]);
                bytesJasonParse[r] = j[3] / goals;
                for (int k = 0; k < kinds; k++) {
                    splitText[k][r] = t[3 + k] / 1e3 / goals;
                    splitJason[k][r] = j[5 + k] / 1e3 / goals;
                    threadCpuText[r] += splitText[k][r];
                    threadCpuJason[r] += splitJason[k][r];
                }
            }
        }
        double t = Report.median(text);
        double j = Report.median(jason);
        report.line("goals.small_goals." + goals + ".text.goals_per_second", t, "goals/s");
        report.line("goals.small_goals." + goals + ".predicates.goals_per_second", Report.median(built), "goals/s");
        report.line("goals.small_goals." + goals + ".jason.goals_per_second", j, "goals/s");
        report.line("goals.small_goals." + goals + ".jason_all_at_once.goals_per_second",
                java.util.Arrays.stream(jasonAll).filter(x -> !Double.isNaN(x)).max().orElse(Double.NaN), "goals/s");
        double jp = Report.median(jasonParsed);
        report.line("goals.small_goals." + goals + ".jason_parsing_text.goals_per_second", jp, "goals/s");
        report.line("goals.small_goals.text.ratio_vs_jason", t / j, "x");
        report.line("goals.small_goals.text.ratio_vs_jason_parsing_text", t / jp, "x");
        report.line("goals.small_goals.text.ratio_vs_target_300000", t / 300_000.0, "x");
        // the figure the issue quotes for Jason's many-goals scenario on this machine (a quieter moment)
        report.line("goals.small_goals.text.ratio_vs_jason_quoted_92000", t / 92_000.0, "x");
        // the process's CPU time per goal (every thread: JIT, GC, the idle workers' spinning), steadier under load
        double ct = Report.median(cpuText);
        double cj = Report.median(cpuJason);
        report.line("goals.small_goals.text.cpu_us_per_goal", ct, "us");
        report.line("goals.small_goals.jason.cpu_us_per_goal", cj, "us");
        report.line("goals.small_goals.text.cpu_ratio_vs_jason", cj / ct, "x");
        // the same from the threads' own clocks (Linux: nanoseconds, native threads included; a
        // thread ended inside the window is missed): fine enough to compare rounds and builds
        double tt = Report.median(threadCpuText);
        double tj = Report.median(threadCpuJason);
        report.line("goals.small_goals.text.thread_cpu_us_per_goal", tt, "us");
        report.line("goals.small_goals.jason.thread_cpu_us_per_goal", tj, "us");
        report.line("goals.small_goals.text.thread_cpu_ratio_vs_jason", tj / tt, "x");
        report.note("goals: text, CPU by thread (medians): " + TaskCpu.format(medians(splitText)));
        report.note("goals: jason, CPU by thread (medians): " + TaskCpu.format(medians(splitJason)));
        report.line("goals.small_goals.text.bytes_per_goal", Report.median(bytesText), "B");
        report.line("goals.small_goals.predicates.bytes_per_goal", Report.median(bytesBuilt), "B");
        report.line("goals.small_goals.jason.bytes_per_goal", Report.median(bytesJason), "B");
        report.line("goals.small_goals.jason.parse_bytes_per_goal", Report.median(bytesJasonParse), "B");
    }

    private static double[] nans(int n) {
        double[] a = new double[n];
        java.util.Arrays.fill(a, Double.NaN);
        return a;
    }

    private static double[] medians(double[][] byKind) {
        double[] m = new double[byKind.length];
        for (int k = 0; k < m.length; k++) {
            m[k] = Report.median(byKind[k]);
        }
        return m;
    }

    private static GoalManagerImpl newManager() {
        GoalManagerImpl gm = GoalManagerImpl.builder().build();
        if (!gm.loadScriptText(SCRIPT, "bench-goals.asl").ok()) {
            throw new IllegalStateException("bench script does not load");
        }
        gm.getStateMachine().assertFact("ready(self)");
        return gm;
    }

    /**
     * Goals per second for {@code n} goals submitted at once from one thread, checked afterwards:
     * as text ({@code tick(self,gI)}, parsed by {@code submitGoal(String)}) or as predicates built
     * beforehand (as a component would give them). Returns goals/s, and the bytes allocated and
     * the process's CPU nanoseconds from the first submit to the last goal's end, then its threads' CPU
     * nanoseconds in that window by kind ({@link TaskCpu}).
     */
    private static double[] smallGoals(int n, boolean asText) {
        try (GoalManagerImpl gm = newManager()) {
            long[] ids = new long[n];
            Predicate[] goals = new Predicate[n];
            String[] texts = new String[n];
            for (int i = 0; i < n; i++) {
                if (asText) {
                    texts[i] = "tick(self,g" + i + ")";
                } else {
                    goals[i] = new Predicate("tick", SELF, new Symbol("g" + i));
                }
            }
            long a0 = Allocation.total();
            long c0 = Allocation.processCpuNanos();
            TaskCpu tasks = TaskCpu.start();
            long t0 = System.nanoTime();
            if (asText) {
                for (int i = 0; i < n; i++) {
                    ids[i] = gm.submitGoal(texts[i]);
                }
            } else {
                for (int i = 0; i < n; i++) {
                    ids[i] = gm.submitGoal(goals[i]);
                }
            }
            for (long id : ids) {
                if (gm.joinOnGoal(id, 120_000) != GoalStatus.SUCCEEDED) {
                    throw new IllegalStateException("goal " + id + " did not succeed: " + gm.getBasicGoalManager().getGoal(id));
                }
            }
            long t = System.nanoTime() - t0;
            long cpu = Allocation.processCpuNanos() - c0;
            long[] split = tasks.since();
            long bytes = Allocation.total() - a0;
            for (int i = 0; i < n; i++) {
                if (!gm.getStateMachine().holds("ticked(g" + i + ")")) {
                    throw new IllegalStateException("effect of goal " + i + " missing");
                }
            }
            List<GoalInfo> infos = gm.getGoals();
            if (infos.size() != n || infos.stream().anyMatch(g -> g.status() != GoalStatus.SUCCEEDED)) {
                throw new IllegalStateException("goal statuses not recorded");
            }
            double[] out = new double[3 + split.length];
            out[0] = n / (t / 1e9);
            out[1] = bytes;
            out[2] = cpu;
            for (int k = 0; k < split.length; k++) {
                out[3 + k] = split[k];
            }
            return out;
        }
    }

    /** {@code n} sleeping goals before the measured ones, for the JIT: their wall and CPU time as {@code first_round.*}. */
    private static void warmUp(Report report, int n) {
        try (GoalManagerImpl gm = newManager()) {
            long[] ids = new long[n];
            long cpu0 = Allocation.processCpuNanos();
            long t0 = System.nanoTime();
            for (int i = 0; i < n; i++) {
                ids[i] = gm.submitGoal("nap(self)");
            }
            for (long id : ids) {
                gm.joinOnGoal(id, 60_000);
            }
            report.line("goals.sleeping_goals.first_round.wall_time", (System.nanoTime() - t0) / 1e9, "s");
            report.line("goals.sleeping_goals.first_round.cpu_time", (Allocation.processCpuNanos() - cpu0) / 1e9, "s");
        }
    }

    private static void sleepingGoals(Report report, int n) throws IOException {
        // the peak RSS is the sleepers': give back what the small goals' rounds grew (a full GC shrinks
        // the heap), then reset the kernel's high-water mark (Linux: 5 to clear_refs)
        System.gc();
        Path clear = Path.of("/proc/self/clear_refs");
        if (Files.isWritable(clear)) {
            try {
                Files.writeString(clear, "5");
            } catch (IOException e) {
                report.note("goals: peak RSS not reset (" + e.getMessage() + "): it includes the rounds before");
            }
        }
        try (GoalManagerImpl gm = newManager()) {
            long[] ids = new long[n];
            long cpu0 = Allocation.processCpuNanos();
            long bytes0 = Allocation.total();
            long gc0 = gcMillis();
            long t0 = System.nanoTime();
            for (int i = 0; i < n; i++) {
                ids[i] = gm.submitGoal("nap(self)");
            }
            double submitted = (System.nanoTime() - t0) / 1e9;
            int peakThreads = 0;
            int peakGoalThreads = 0;
            for (long id : ids) {
                while (gm.joinOnGoal(id, 50) != GoalStatus.SUCCEEDED) {
                    peakThreads = Math.max(peakThreads, ManagementFactory.getThreadMXBean().getThreadCount());
                    peakGoalThreads = Math.max(peakGoalThreads, gm.getEnvironment().getExecutor().getWorkerCount());
                    GoalStatus s = gm.getGoalStatus(id);
                    if (s.isTerminated() && s != GoalStatus.SUCCEEDED) {
                        throw new IllegalStateException("sleeping goal " + id + " failed");
                    }
                }
            }
            double seconds = (System.nanoTime() - t0) / 1e9;
            peakThreads = Math.max(peakThreads, ManagementFactory.getThreadMXBean().getPeakThreadCount());
            report.line("goals.sleeping_goals." + n + ".wall_time", seconds, "s");
            report.line("goals.sleeping_goals.ratio_vs_target_3s", seconds / 3.0, "x");
            // on a loaded machine the wall time says little: the process's processor time and the
            // collector's share of the wall time (pauses) say where it went
            report.line("goals.sleeping_goals.submit_time", submitted, "s");
            report.line("goals.sleeping_goals.cpu_time", (Allocation.processCpuNanos() - cpu0) / 1e9, "s");
            report.line("goals.sleeping_goals.bytes_allocated_per_goal", (double) (Allocation.total() - bytes0) / n, "B");
            report.line("goals.sleeping_goals.gc_time", (gcMillis() - gc0) / 1e3, "s");
            report.line("goals.sleeping_goals.peak_threads", peakThreads, "threads");
            report.line("goals.sleeping_goals.peak_goal_threads", peakGoalThreads, "threads");
            double rss = peakRssMiB();
            report.line("goals.sleeping_goals.peak_rss", rss, "MiB");
            report.line("goals.sleeping_goals.ratio_vs_target_1GiB", rss / 1024.0, "x");
            Runtime rt = Runtime.getRuntime();
            System.gc(); // what the 2,000 ended goals still hold, not the garbage they left
            report.line("goals.sleeping_goals.heap_live_after_gc", (rt.totalMemory() - rt.freeMemory()) / 1048576.0, "MiB");
        }
    }

    /** Time the collectors paused the program so far (not G1's concurrent cycles, JDK 21+). */
    private static long gcMillis() {
        long t = 0;
        for (java.lang.management.GarbageCollectorMXBean b : ManagementFactory.getGarbageCollectorMXBeans()) {
            if (!b.getName().contains("Concurrent")) {
                t += Math.max(0, b.getCollectionTime());
            }
        }
        return t;
    }

    private static double peakRssMiB() throws IOException {
        Path status = Path.of("/proc/self/status");
        if (!Files.exists(status)) {
            return -1;
        }
        for (String line : Files.readAllLines(status)) {
            if (line.startsWith("VmHWM:")) {
                return Long.parseLong(line.replaceAll("[^0-9]", "")) / 1024.0;
            }
        }
        return -1;
    }
}
