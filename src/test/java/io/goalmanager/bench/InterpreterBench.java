package io.goalmanager.bench;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.goal.GoalStatus;

import java.lang.reflect.Method;

/**
 * {@code bin/bench interpreter}: a 1,000,000-iteration ASL {@code for} loop with one {@code op:+}
 * per iteration, against the same loop in Java calling the operator reflectively, in the same run.
 * Targets: at most 200 ns per iteration, and within 20x of the reflective Java loop.
 */
public final class InterpreterBench implements Bench.Benchmark {
    private static final String SCRIPT = String.join("\n",
            "() = count(int ?n) {",
            "  java.lang.Double !sum = 0.0;",
            "  for (!i = 0; !i lt ?n; !i ++) {",
            "    !sum = op:+(!sum, !i);",
            "  }",
            "}");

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

    static void measure(Report report, String[] args) throws Exception {
        int n = args.length > 0 ? Integer.parseInt(args[0]) : 1_000_000;
        int runs = args.length > 1 ? Integer.parseInt(args[1]) : 7;
        try (GoalManagerImpl gm = GoalManagerImpl.builder().build()) {
            if (!gm.loadScriptText(SCRIPT, "bench.asl").ok()) {
                throw new IllegalStateException("bench script does not load");
            }
            for (int i = 0; i < 3; i++) {
                runAsl(gm, n); // warm-up
            }
            double[] asl = new double[runs];
            double[] java = new double[runs];
            for (int r = 0; r < runs; r++) {
                asl[r] = runAsl(gm, n) / n;
                java[r] = runJava(n) / n;
            }
            double a = Report.median(asl);
            double j = Report.median(java);
            report.line("interpreter.for_loop_op_plus.ns_per_iteration", a, "ns");
            report.line("interpreter.for_loop_op_plus.iterations_per_second", 1e9 / a, "it/s");
            report.line("interpreter.java_reflective_loop.ns_per_iteration", j, "ns");
            report.line("interpreter.ratio_vs_java_reflective", a / j, "x");
            report.line("interpreter.ratio_vs_target_200ns", a / 200.0, "x");
            report.line("interpreter.ratio_vs_jason_530ns", a / 530.0, "x");
        }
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
