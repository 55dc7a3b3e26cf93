package io.goalmanager.bench;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.Supplier;

/**
 * Runs the project's benchmarks: {@code Bench NAME...}, or every benchmark without a name.
 * Each prints lines {@code name: value unit}. Add a benchmark by adding it to {@link #benchmarks()}.
 */
public final class Bench {

    /** One benchmark: prints its figures to {@link Report}. */
    public interface Benchmark {
        void run(Report report) throws Exception;
    }

    private Bench() {
    }

    /** The benchmarks by name, in the order a run of all of them takes. */
    static Map<String, Supplier<Benchmark>> benchmarks() {
        Map<String, Supplier<Benchmark>> m = new LinkedHashMap<>();
        m.put("belief", BeliefBenchmark::new);
        m.put("interpreter", InterpreterBench::new);
        m.put("goals", GoalsBench::new);
        m.put("parse", () -> report -> ParseBench.main(new String[0]));
        m.put("service", () -> report -> ServiceBench.main(new String[0]));
        m.put("plan", PlanBench::new);
        m.put("remote", RemoteBench::new);
        return m;
    }

    /**
     * Entry point.
     *
     * @param args benchmark names; none means all
     */
    public static void main(String[] args) throws Exception {
        Map<String, Supplier<Benchmark>> all = benchmarks();
        if (args.length == 1 && args[0].equals("--list")) {
            System.out.println(String.join(" ", all.keySet()));
            return;
        }
        List<String> names = new ArrayList<>(args.length == 0 ? all.keySet() : List.of(args));
        for (String n : names) {
            if (!all.containsKey(n)) {
                System.err.println("bench: unknown benchmark '" + n + "'; known: " + String.join(" ", all.keySet()));
                System.exit(2);
            }
        }
        Report report = new Report(System.out);
        for (String n : names) {
            long t0 = System.nanoTime();
            all.get(n).get().run(report);
            report.line("bench." + n + ".wall_time", (System.nanoTime() - t0) / 1e9, "s");
        }
    }
}
