package io.goalmanager.bench;

import io.goalmanager.GoalManagerImpl;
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
 * submitted at once, end to end, every status and effect checked (target at least 150,000
 * goals/s; Jason 3.2.1 runs comparable goals at about 136,000/s here); and 2,000 goals that
 * each sleep 1 s at the same time (target: all done within 3 s, memory reported).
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
        int sleepers = args.length > 2 ? Integer.parseInt(args[2]) : 2_000;
        double[] rates = new double[runs];
        for (int r = -5; r < runs; r++) {
            double rate = smallGoals(goals);
            if (r >= 0) {
                rates[r] = rate;
            }
        }
        double median = Report.median(rates);
        report.line("goals.small_goals." + goals + ".goals_per_second", median, "goals/s");
        report.line("goals.small_goals.ratio_vs_target_150000", median / 150_000.0, "x");
        report.line("goals.small_goals.ratio_vs_jason_136000", median / 136_000.0, "x");
        sleepingGoals(report, sleepers);
    }

    private static GoalManagerImpl newManager() {
        GoalManagerImpl gm = GoalManagerImpl.builder().build();
        if (!gm.loadScriptText(SCRIPT, "bench-goals.asl").ok()) {
            throw new IllegalStateException("bench script does not load");
        }
        gm.getStateMachine().assertFact("ready(self)");
        return gm;
    }

    /** Goals per second for {@code n} goals submitted at once, checked afterwards. */
    private static double smallGoals(int n) {
        try (GoalManagerImpl gm = newManager()) {
            long[] ids = new long[n];
            // goals given as predicates (as a component would): the text parser is measured elsewhere
            Predicate[] goals = new Predicate[n];
            for (int i = 0; i < n; i++) {
                goals[i] = new Predicate("tick", SELF, new Symbol("g" + i));
            }
            long t0 = System.nanoTime();
            for (int i = 0; i < n; i++) {
                ids[i] = gm.submitGoal(goals[i]);
            }
            for (long id : ids) {
                if (gm.joinOnGoal(id, 120_000) != GoalStatus.SUCCEEDED) {
                    throw new IllegalStateException("goal " + id + " did not succeed: " + gm.getBasicGoalManager().getGoal(id));
                }
            }
            long t = System.nanoTime() - t0;
            for (int i = 0; i < n; i++) {
                if (!gm.getStateMachine().holds("ticked(g" + i + ")")) {
                    throw new IllegalStateException("effect of goal " + i + " missing");
                }
            }
            List<GoalInfo> infos = gm.getGoals();
            if (infos.size() != n || infos.stream().anyMatch(g -> g.status() != GoalStatus.SUCCEEDED)) {
                throw new IllegalStateException("goal statuses not recorded");
            }
            return n / (t / 1e9);
        }
    }

    private static void sleepingGoals(Report report, int n) throws IOException {
        try (GoalManagerImpl gm = newManager()) {
            long[] ids = new long[n];
            long t0 = System.nanoTime();
            for (int i = 0; i < n; i++) {
                ids[i] = gm.submitGoal("nap(self)");
            }
            int peakThreads = 0;
            for (long id : ids) {
                while (gm.joinOnGoal(id, 50) != GoalStatus.SUCCEEDED) {
                    peakThreads = Math.max(peakThreads, ManagementFactory.getThreadMXBean().getThreadCount());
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
            report.line("goals.sleeping_goals.peak_threads", peakThreads, "threads");
            report.line("goals.sleeping_goals.peak_rss", peakRssMiB(), "MiB");
            Runtime rt = Runtime.getRuntime();
            System.gc(); // what the 2,000 ended goals still hold, not the garbage they left
            report.line("goals.sleeping_goals.heap_live_after_gc", (rt.totalMemory() - rt.freeMemory()) / 1048576.0, "MiB");
        }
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
