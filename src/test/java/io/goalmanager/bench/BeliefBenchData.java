package io.goalmanager.bench;

import alice.tuprolog.NoMoreSolutionException;
import alice.tuprolog.Prolog;
import alice.tuprolog.SolveInfo;
import alice.tuprolog.Struct;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;

import java.lang.management.ManagementFactory;
import java.lang.management.MemoryMXBean;
import java.util.ArrayList;
import java.util.List;

/** The belief benchmark's facts and terms, raw tuProlog helpers and JVM readings (static helpers only). */
final class BeliefBenchData {
    /** Rooms of the benchmark's house. */
    static final int ROOMS = 100;

    private BeliefBenchData() {
    }

    static Term at(int i) {
        return new Predicate("at", new Symbol("obj" + i), new Symbol("room" + (i % ROOMS)));
    }
    static Term owner(int i) {
        return new Predicate("owner", new Symbol("obj" + i), new Symbol("person" + i));
    }
    static List<Term> data(int n) {
        List<Term> facts = new ArrayList<>(n);
        for (int j = 0; j < ROOMS; j++) {
            facts.add(new Predicate("connected", new Symbol("hallway"), new Symbol("room" + j)));
            facts.add(new Predicate("connected", new Symbol("room" + j), new Symbol("room" + ((j + 1) % ROOMS))));
        }
        int half = (n - facts.size()) / 2;
        for (int i = 0; i < half; i++) {
            facts.add(at(i));
        }
        for (int i = 0; facts.size() < n; i++) {
            facts.add(owner(i));
        }
        return facts;
    }
    static int objects(int n) {
        return (n - 2 * ROOMS) / 2;
    }
    static Struct rawAt(int i) {
        return new Struct("at", new Struct("obj" + i), new Struct("room" + (i % ROOMS)));
    }
    static Struct toStruct(Term t) {
        alice.tuprolog.Term[] args = new alice.tuprolog.Term[t.size()];
        for (int i = 0; i < args.length; i++) {
            args[i] = new Struct(t.get(i).getName());
        }
        return new Struct(t.getName(), args);
    }
    /** Solves and counts every solution, as the belief's query does. */
    static int solutions(Prolog p, Struct goal) {
        int count = 0;
        SolveInfo info = p.solve(goal);
        try {
            while (info.isSuccess()) {
                count++;
                if (!p.hasOpenAlternatives()) {
                    break;
                }
                info = p.solveNext();
            }
        } catch (NoMoreSolutionException e) {
            // done
        } finally {
            p.solveEnd();
        }
        return count;
    }
    static long usedAfterGc() {
        MemoryMXBean m = ManagementFactory.getMemoryMXBean();
        long used = Long.MAX_VALUE;
        // until it stops falling: a collection may finish what the last one left (finalizers, references)
        for (int i = 0; i < 6; i++) {
            System.gc();
            long u = m.getHeapMemoryUsage().getUsed();
            if (u >= used) {
                break;
            }
            used = u;
        }
        return used;
    }
    /** Collections so far, of every collector. */
    static long collections() {
        long n = 0;
        for (java.lang.management.GarbageCollectorMXBean g : ManagementFactory.getGarbageCollectorMXBeans()) {
            n += Math.max(0, g.getCollectionCount());
        }
        return n;
    }
    /** {@code -Dbench.sizes=1000,100000} picks other sizes (at least 400 facts each). */
    static int[] sizes() {
        String p = System.getProperty("bench.sizes");
        if (p == null || p.isBlank()) {
            return BeliefBenchmark.DEFAULT_SIZES;
        }
        return java.util.Arrays.stream(p.split(",")).mapToInt(x -> Math.max(400, Integer.parseInt(x.trim()))).toArray();
    }

    static void check(boolean ok, String what) {
        if (!ok) {
            throw new IllegalStateException("benchmark self-check failed: " + what);
        }
    }

    /** True when {@code bench.ops} (comma-separated operation names; all when unset) names {@code op}. */
    static boolean selected(String op) {
        String ops = System.getProperty("bench.ops");
        return ops == null || ops.isBlank() || java.util.Arrays.asList(ops.split(",")).contains(op);
    }
}
