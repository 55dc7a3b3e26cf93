package io.goalmanager.bench;

import alice.tuprolog.InvalidLibraryException;
import alice.tuprolog.InvalidTheoryException;
import alice.tuprolog.Prolog;
import alice.tuprolog.Struct;
import alice.tuprolog.Theory;
import alice.tuprolog.Var;
import io.goalmanager.belief.PrologBelief;
import io.goalmanager.belief.PrologLimits;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;

import java.lang.management.ManagementFactory;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Random;
import java.util.function.IntSupplier;

import static io.goalmanager.bench.BeliefBenchData.*;

/**
 * The belief against raw tuProlog doing the same work, at 1k, 10k, 100k and 1M facts, with a
 * {@code java.util.HashSet} of the same terms as the machine's baseline.
 *
 * <p>Data at size N: 200 {@code connected/2} facts (a hallway linked to 100 rooms, each room to the
 * next), then {@code at(obj<i>,room<i%100>)} and {@code owner(obj<i>,person<i>)}, half each. Rules:
 * {@code reachable(X) :- connected(hallway,X).} and
 * {@code reachable(X) :- connected(hallway,Y), connected(Y,X).}
 *
 * <p>Figures are medians over many timed batches after warm-up, in microseconds per operation.
 * Raw tuProlog's retract is linear in the clauses of a functor, so its retract is measured at 1k
 * and 10k only; its queries up to 100k (at 1M one of its scans takes a second). Memory is heap
 * used after full collections, with and without the belief, per fact.
 *
 * <p>{@code -Dbench.label=NAME.} prefixes every figure with {@code NAME.} ({@code bin/bench} runs the
 * benchmark under the default JVM flags, then again as {@code tuned.} under its own).
 */
final class BeliefBenchmark implements Bench.Benchmark {
    static final int[] DEFAULT_SIZES = {1_000, 10_000, 100_000, 1_000_000};
    private static final int RAW_RETRACT_MAX = 10_000;
    private static final int RAW_MAX = 100_000;
    /** The sizes whose figures have targets (1 us for a change or a bound query at 1M, 100 bytes per fact). */
    private static final int TARGET_SIZE = 1_000_000;
    private static final double TARGET_US = 1.0;
    private static final double TARGET_BYTES = 100;
    /** Changes per batch while the heap settles, and the page faults per change that count as settled. */
    private static final int SETTLE_BATCH = 100_000;
    private static final double SETTLE_FAULTS = 0.002;
    /**
     * Operations faster than this (ns) get more warm-up while the heap faults: there a page fault
     * (several us) would be most of the figure. Slower ones (copies, rules) allocate enough that
     * they fault in any heap.
     */
    private static final long FAULT_BOUND_NS = 20_000;
    private static final String RULES = "reachable(X) :- connected(hallway,X).\n"
            + "reachable(X) :- connected(hallway,Y), connected(Y,X).\n";
    private static final String[] LIBRARIES = {"alice.tuprolog.lib.BasicLibrary", "alice.tuprolog.lib.ISOLibrary"};

    /** Seconds spent on one measurement (a third of it warm-up). */
    private final double budget;
    /** Solutions of the many-solutions query, by size. */
    private final Map<Integer, Integer> solutionsMany = new LinkedHashMap<>();
    /** Prefix of the notes ({@code bench.label}, as {@link Report} puts before every figure). */
    private final String label = System.getProperty("bench.label", "");
    /** Page faults per operation of each timing figure's measurements, by name. */
    private final Map<String, List<Double>> faults = new LinkedHashMap<>();
    /** Page faults per operation of the last {@link #measure} (NaN where the system does not say). */
    private double lastFaults = Double.NaN;
    /** Where {@link #settle}'s garbage goes (a field, so that the JIT cannot drop the allocations). */
    private Object sink;
    /** True under G1: see {@link #measure}. */
    private final boolean g1 = ManagementFactory.getGarbageCollectorMXBeans().stream().anyMatch(g -> g.getName().startsWith("G1"));

    BeliefBenchmark() {
        this(Double.parseDouble(System.getProperty("bench.budget", "0.4")));
    }

    BeliefBenchmark(double budgetSeconds) {
        this.budget = budgetSeconds;
    }

    @Override
    public void run(Report report) throws Exception {
        report.note("belief: PrologBelief vs raw tuProlog 3.3.0; medians in us per operation");
        report.note("belief: JVM " + System.getProperty("java.version") + ", collector "
                + ManagementFactory.getGarbageCollectorMXBeans().stream().map(g -> g.getName()).reduce((a, b) -> a + " + " + b).orElse("?")
                + ", max heap " + (Runtime.getRuntime().maxMemory() >> 20) + " MiB, flags " + ManagementFactory.getRuntimeMXBean().getInputArguments());
        Map<String, Double> figures = new LinkedHashMap<>();
        int[] sizes = sizes();
        long t0 = System.nanoTime();
        for (int n : sizes) {
            memory(n, report, figures);
        }
        phase(report, "memory", t0);
        int rounds = Integer.getInteger("bench.rounds", 5);
        // A silent pass first, so that the JIT has compiled the belief and tuProlog before anything
        // counts; on 1,000 facts whatever the sizes (raw tuProlog at 1M: seconds per query)
        BeliefBenchmark warmUp = new BeliefBenchmark(budget / 2);
        Report silent = new Report(new java.io.PrintStream(java.io.OutputStream.nullOutputStream()));
        boolean raw = Boolean.parseBoolean(System.getProperty("bench.raw", "true"));
        int warmSize = Math.min(1_000, java.util.Arrays.stream(sizes).min().getAsInt());
        warmUp.benchBelief(warmSize, silent, new LinkedHashMap<>());
        if (raw) {
            warmUp.benchRaw(warmSize, silent, new LinkedHashMap<>());
        }
        phase(report, "warm-up pass", t0);
        settle(java.util.Arrays.stream(sizes).max().getAsInt(), report);
        phase(report, "settling", t0);
        // rounds interleave the sizes, and each figure is the median of its rounds' medians: a
        // shared 2-core machine has slow stretches that would otherwise land on one size only
        Map<String, List<Double>> byRound = new LinkedHashMap<>();
        for (int r = 0; r < rounds; r++) {
            for (int n : sizes) {
                Map<String, Double> one = new LinkedHashMap<>();
                benchBelief(n, silent, one);
                benchHashSet(n, silent, one);
                one.forEach((k, v) -> byRound.computeIfAbsent(k, x -> new ArrayList<>()).add(v));
            }
        }
        phase(report, rounds + " rounds", t0);
        for (Map.Entry<String, List<Double>> e : byRound.entrySet()) {
            double[] a = e.getValue().stream().mapToDouble(Double::doubleValue).toArray();
            put(report, figures, e.getKey(), Report.median(a), "us");
            faultsNote(report, e.getKey());
            if (e.getKey().startsWith("belief.query_bound_arg2_many.")) {
                String n = e.getKey().substring("belief.query_bound_arg2_many.".length());
                line(report, "belief.query_bound_arg2_many.solutions." + n, solutionsMany.get(Integer.parseInt(n)), "solutions");
            }
        }
        if (raw) {
            for (int n : sizes) {
                if (n <= RAW_MAX) {
                    benchRaw(n, report, figures);
                } else {
                    report.note("raw." + n + ": not measured (raw tuProlog scans every clause for an unbound first argument: seconds per query)");
                }
            }
        }
        phase(report, "raw tuProlog", t0);
        ratios(report, figures, sizes);
        for (String op : new String[] {"retract_assert", "query_ground", "query_bound_arg1", "query_bound_arg2"}) {
            Double small = figures.get("belief." + op + ".1000");
            Double big = figures.get("belief." + op + ".100000");
            if (small != null && big != null) {
                line(report, "belief." + op + ".growth_1k_to_100k", big / small, "x");
            }
        }
        Double setSmall = figures.get("baseline.hashset_remove_add.1000");
        Double setBig = figures.get("baseline.hashset_remove_add.100000");
        Double small = figures.get("belief.retract_assert.1000");
        Double big = figures.get("belief.retract_assert.100000");
        if (setSmall != null && setBig != null && small != null && big != null) {
            line(report, "baseline.hashset_remove_add.growth_1k_to_100k", setBig / setSmall, "x");
            line(report, "belief.retract_assert.growth_vs_hashset_growth", (big / small) / (setBig / setSmall), "");
        }
        for (String key : new ArrayList<>(figures.keySet())) {
            if (!key.startsWith("raw.")) {
                continue;
            }
            String rest = key.substring("raw.".length());
            Double ours = figures.get("belief." + rest);
            if (ours != null) {
                line(report, "belief.ratio_vs_raw." + rest, ours / figures.get(key), "");
            }
        }
    }

    /** A note of the seconds since {@code t0} at the end of a phase (where a run's wall time goes). */
    private void phase(Report report, String what, long t0) {
        report.note(label + "belief: " + what + " done at " + Math.round((System.nanoTime() - t0) / 1e9) + " s");
    }

    /**
     * Each size's retract+assert over the hash set's remove+add of the same run, and at the target
     * size the figures over their targets (below 1 meets a target).
     */
    private void ratios(Report report, Map<String, Double> figures, int[] sizes) {
        for (int n : sizes) {
            Double ours = figures.get("belief.retract_assert." + n);
            Double set = figures.get("baseline.hashset_remove_add." + n);
            if (ours != null && set != null) {
                line(report, "belief.retract_assert.ratio_vs_hashset." + n, ours / set, "");
            }
        }
        String t = "." + TARGET_SIZE;
        for (String op : new String[] {"retract_assert", "query_bound_arg1", "query_bound_arg2"}) {
            Double v = figures.get("belief." + op + t);
            if (v != null) {
                line(report, "belief." + op + ".ratio_vs_target_1us" + t, v / TARGET_US, "");
            }
        }
        Double mem = figures.get("belief.memory" + t);
        Double setMem = figures.get("baseline.hashset.memory" + t);
        if (mem != null && setMem != null) {
            line(report, "belief.memory.ratio_vs_hashset" + t, mem / setMem, "");
            line(report, "belief.memory.ratio_vs_target_100B" + t, mem / TARGET_BYTES, "");
        }
    }

    /**
     * Bytes per fact, from heap used after full collections: what the belief holds beyond the
     * terms it was given (it keeps none of them: that is all it holds), what a {@code HashSet}
     * holds beyond the same terms, and the terms themselves. Below a million facts, as many
     * beliefs (and sets) of the same terms as make a million facts, so that the heap's granularity
     * does not count and each belief's fixed cost does. Deterministic to a few bytes.
     */
    private void memory(int n, Report report, Map<String, Double> figures) {
        int copies = Math.max(1, 1_000_000 / n);
        long none = usedAfterGc();
        List<Term> terms = data(n);
        long base = usedAfterGc();
        List<PrologBelief> beliefs = new ArrayList<>(copies);
        for (int c = 0; c < copies; c++) {
            PrologBelief b = new PrologBelief();
            for (Term f : terms) {
                b.assertFact(f);
            }
            beliefs.add(b);
        }
        long withBeliefs = usedAfterGc();
        List<java.util.HashSet<Term>> sets = new ArrayList<>(copies);
        for (int c = 0; c < copies; c++) {
            sets.add(new java.util.HashSet<>(terms));
        }
        long withSets = usedAfterGc();
        check(beliefs.get(0).size() == n && sets.get(0).size() == n, "memory sizes");
        double facts = (double) n * copies;
        put(report, figures, "belief.memory." + n, (withBeliefs - base) / facts, "bytes/fact");
        put(report, figures, "baseline.hashset.memory." + n, (withSets - withBeliefs) / facts, "bytes/fact");
        put(report, figures, "baseline.terms.memory." + n, (base - none) / (double) n, "bytes/fact");
        check(terms.size() == n, "terms held while measured");
        beliefs.forEach(PrologBelief::close);
    }

    /**
     * Runs batches of 512 MiB of garbage and {@value #SETTLE_BATCH} retract+asserts on {@code n}
     * facts until the heap is steady: two young collections, and a batch with under
     * {@value #SETTLE_FAULTS} page faults per change ({@code bench.settle} seconds at most, default
     * 60; 0 skips this). Under the default flags G1 sizes the young generation from the heap it has
     * grown to (about 2 GiB at a million facts), and the first pass through it pays a page fault
     * per 4 KiB; a service gets past that once, at start, and so does this benchmark.
     */
    private void settle(int n, Report report) {
        double limit = Double.parseDouble(System.getProperty("bench.settle", "60"));
        if (limit <= 0) {
            return;
        }
        PrologBelief b = new PrologBelief();
        for (Term f : data(n)) {
            b.assertFact(f);
        }
        int objs = objects(n);
        Random rnd = new Random(7);
        long start = System.nanoTime();
        long gc0 = collections();
        double perOp;
        long young;
        do {
            // garbage first: a batch of changes alone allocates too little to go through the young
            // generation within the cap on a loaded machine (0 collections in 60 s at load 29)
            for (int k = 0; k < 8192; k++) {
                sink = new byte[64 << 10];
            }
            long f0 = Allocation.minorFaults();
            for (int k = 0; k < SETTLE_BATCH; k++) {
                int i = rnd.nextInt(objs);
                b.retractFact(at(i));
                b.assertFact(at(i));
            }
            perOp = (Allocation.minorFaults() - f0) / (double) SETTLE_BATCH;
            young = collections() - gc0;
        } while ((young < 2 || perOp >= SETTLE_FAULTS) && System.nanoTime() - start < limit * 1e9);
        b.close();
        report.note(label + "belief: settled at " + n + " facts in " + String.format(java.util.Locale.ROOT, "%.1f s", (System.nanoTime() - start) / 1e9)
                + " (" + young + " collections, last batch " + String.format(java.util.Locale.ROOT, "%.4f", perOp) + " page faults per change)");
    }

    // ------------------------------------------------------------------ our belief

    private void benchBelief(int n, Report report, Map<String, Double> figures) {
        PrologBelief b = new PrologBelief();
        // the first rule query of a JVM runs interpreted, and on a loaded machine took more than
        // the default 2 s bound once: this measures time, not the bounds
        b.setLimits(PrologLimits.DEFAULT.withTimeoutMillis(60_000));
        for (Term f : data(n)) {
            b.assertFact(f);
        }
        b.loadTheory(RULES, "bench-rules.pl");
        int objs = objects(n);
        Random rnd = new Random(42);
        IntSupplier pick = () -> rnd.nextInt(objs);
        // every operation builds its term afresh, like a goal's effect or condition arriving (and as
        // the raw runs build their Structs): a pre-built probe array would be one more cold structure
        Term[] reach = new Term[ROOMS];
        for (int j = 0; j < ROOMS; j++) {
            reach[j] = new Predicate("reachable", new Symbol("room" + j));
        }
        Term many = new Predicate("at", new Variable("?obj"), new Symbol("room5"));
        check(b.query(reach[7]).size() == 2, "reachable(room7) has 2 solutions");
        check(b.query(many).size() == objs / ROOMS + (objs % ROOMS > 5 ? 1 : 0), "at(?obj,room5) count");
        check(b.size() == n, "size " + n);

        String s = "." + n;
        if (selected("retract_assert")) {
            put(report, figures, "belief.retract_assert" + s, measure(() -> {
                int i = pick.getAsInt();
                b.retractFact(at(i));
                b.assertFact(at(i));
            }));
        }
        check(b.size() == n, "size after retract/assert");
        if (selected("query_ground")) {
            put(report, figures, "belief.query_ground" + s, measure(() -> b.query(at(pick.getAsInt()))));
        }
        if (selected("query_bound_arg1")) {
            put(report, figures, "belief.query_bound_arg1" + s, measure(() ->
                    b.query(new Predicate("at", new Symbol("obj" + pick.getAsInt()), new Variable("?room")))));
        }
        if (selected("query_bound_arg2")) {
            put(report, figures, "belief.query_bound_arg2" + s, measure(() ->
                    b.query(new Predicate("owner", new Variable("?obj"), new Symbol("person" + pick.getAsInt())))));
        }
        if (selected("query_bound_arg2_many")) {
            put(report, figures, "belief.query_bound_arg2_many" + s, measure(() -> b.query(many)));
            solutionsMany.put(n, b.query(many).size());
        }
        if (selected("not_query")) {
            put(report, figures, "belief.not_query" + s, measure(() -> b.holds(new Predicate("not",
                    new Predicate("at", new Symbol("obj" + pick.getAsInt()), new Symbol("nowhere"))))));
        }
        if (selected("rule_query")) {
            put(report, figures, "belief.rule_query" + s, measure(() -> b.query(reach[rnd.nextInt(ROOMS)])));
        }
        if (selected("rule_holds")) {
            put(report, figures, "belief.rule_holds" + s, measure(() -> b.holds(reach[rnd.nextInt(ROOMS)])));
        }
        if (selected("copy")) {
            put(report, figures, "belief.copy" + s, measure(() -> b.copy().close()));
        }
        if (selected("copy_then_assert")) {
            put(report, figures, "belief.copy_then_assert" + s, measure(() -> {
                PrologBelief c = b.copy();
                c.assertFact(at(objs + 1));
                c.close();
            }));
        }
        b.close();
    }

    // ------------------------------------------------------------------ memory baseline

    /**
     * The machine's own growth: a {@code java.util.HashSet} of the same terms doing the same
     * remove+add. It does less than the belief (no argument indexes, no order, no lock), so its
     * absolute figure is lower; what it shows is how much slower a random hash lookup gets once
     * the structure no longer fits in the CPU caches.
     */
    private void benchHashSet(int n, Report report, Map<String, Double> figures) {
        java.util.HashSet<Term> set = new java.util.HashSet<>(data(n));
        int objs = objects(n);
        Random rnd = new Random(42);
        put(report, figures, "baseline.hashset_remove_add." + n, measure(() -> {
            int i = rnd.nextInt(objs);
            set.remove(at(i));
            set.add(at(i));
        }));
        check(set.size() == n, "hash set size");
    }

    // ------------------------------------------------------------------ raw tuProlog

    private void benchRaw(int n, Report report, Map<String, Double> figures)
            throws InvalidLibraryException, InvalidTheoryException {
        Prolog p = new Prolog(LIBRARIES);
        for (Term f : data(n)) {
            p.getTheoryManager().assertZ(toStruct(f), true, null, false);
        }
        p.addTheory(new Theory(RULES));
        int objs = objects(n);
        Random rnd = new Random(42);
        String s = "." + n;
        check(solutions(p, new Struct("reachable", new Struct("room7"))) == 2, "raw reachable(room7)");
        if (n <= RAW_RETRACT_MAX) {
            put(report, figures, "raw.retract_assert" + s, measure(() -> {
                int i = rnd.nextInt(objs);
                p.solve(new Struct("retract", rawAt(i)));
                p.solve(new Struct("assertz", rawAt(i)));
            }));
            check(solutions(p, new Struct("at", new Var("O"), new Var("R"))) == objs, "raw size after retract");
        } else {
            report.note("raw.retract_assert" + s + ": not measured (linear per retract: minutes at this size)");
        }
        put(report, figures, "raw.query_ground" + s, measure(() -> solutions(p, rawAt(rnd.nextInt(objs)))));
        put(report, figures, "raw.query_bound_arg1" + s, measure(() ->
                solutions(p, new Struct("at", new Struct("obj" + rnd.nextInt(objs)), new Var("R")))));
        put(report, figures, "raw.query_bound_arg2" + s, measure(() ->
                solutions(p, new Struct("owner", new Var("O"), new Struct("person" + rnd.nextInt(objs))))));
        put(report, figures, "raw.query_bound_arg2_many" + s, measure(() ->
                solutions(p, new Struct("at", new Var("O"), new Struct("room5")))));
        put(report, figures, "raw.rule_query" + s, measure(() ->
                solutions(p, new Struct("reachable", new Struct("room" + rnd.nextInt(ROOMS))))));
    }

    // ------------------------------------------------------------------ timing

    /** A timing figure just {@link #measure}d (its page faults per operation are kept for {@link #faultsNote}). */
    private void put(Report report, Map<String, Double> figures, String name, double micros) {
        put(report, figures, name, micros, "us");
        if (!Double.isNaN(lastFaults)) {
            faults.computeIfAbsent(name, k -> new ArrayList<>()).add(lastFaults);
        }
    }

    /** At the target size, a note with the median page faults per operation of a figure's rounds. */
    private void faultsNote(Report report, String name) {
        List<Double> f = faults.get(name);
        if (name.endsWith("." + TARGET_SIZE) && f != null) {
            double m = Report.median(f.stream().mapToDouble(Double::doubleValue).toArray());
            report.note(label + name + ": " + String.format(java.util.Locale.ROOT, "%.4f", m) + " page faults per operation while measured (median of rounds)");
        }
    }

    private void put(Report report, Map<String, Double> figures, String name, double value, String unit) {
        figures.put(name, value);
        line(report, name, value, unit);
    }

    private void line(Report report, String name, double value, String unit) {
        report.line(name, value, unit);
    }

    /**
     * Median microseconds per call of {@code op}: warm-up for a third of the budget (longer for a
     * fast operation while the heap still faults its pages in), then timed batches (sized to take
     * about 20 us each, so the clock's cost does not count) for the rest. Sets
     * {@link #lastFaults}, the page faults per operation while timed.
     *
     * <p>Under the parallel collector a full collection first, so that the garbage of the last
     * measurement is not collected during this one. Not under G1 ({@code -Dbench.gc} overrides):
     * there a full collection shrinks the heap, and the next measurement pays the kernel's page
     * faults for the memory committed again (measured: 0.1-0.25 faults per retract+assert at 1M,
     * 20-25 us each on these machines, which made the figure 3-4.5 us instead of 0.8); a service
     * running under G1 reaches a steady heap and no longer faults.
     */
    private double measure(Runnable op) {
        if (Boolean.parseBoolean(System.getProperty("bench.gc", String.valueOf(!g1)))) {
            System.gc();
        }
        long budgetNs = (long) (budget * 1e9);
        long warmEnd = System.nanoTime() + budgetNs / 3;
        int warm = 0;
        while (System.nanoTime() < warmEnd || warm < 3) {
            op.run();
            warm++;
        }
        long t0 = System.nanoTime();
        op.run();
        long one = Math.max(1, System.nanoTime() - t0);
        if (one < FAULT_BOUND_NS) {
            // more warm-up while the heap still faults (see settle): slices of a sixth of the
            // budget until one pays fewer than SETTLE_FAULTS faults per operation, 3 s at most
            long cap = System.nanoTime() + 3_000_000_000L;
            while (System.nanoTime() < cap) {
                long f0 = Allocation.minorFaults();
                long sliceEnd = System.nanoTime() + budgetNs / 6;
                long n = 0;
                while (System.nanoTime() < sliceEnd) {
                    op.run();
                    n++;
                }
                long f1 = Allocation.minorFaults();
                if (f0 < 0 || f1 < 0 || (f1 - f0) < SETTLE_FAULTS * n) {
                    break;
                }
            }
        }
        long faults0 = Allocation.minorFaults();
        long ops = 0;
        int batch = (int) Math.max(1, Math.min(10_000, 20_000 / one));
        List<Double> samples = new ArrayList<>();
        long end = System.nanoTime() + budgetNs * 2 / 3;
        while ((System.nanoTime() < end && samples.size() < 200_000) || samples.size() < 5) {
            long s = System.nanoTime();
            for (int i = 0; i < batch; i++) {
                op.run();
            }
            samples.add((System.nanoTime() - s) / 1e3 / batch);
            ops += batch;
        }
        long faults1 = Allocation.minorFaults();
        lastFaults = faults0 < 0 || faults1 < 0 ? Double.NaN : (faults1 - faults0) / (double) Math.max(1, ops);
        double[] a = new double[samples.size()];
        for (int i = 0; i < a.length; i++) {
            a[i] = samples.get(i);
        }
        return Report.median(a);
    }
}
