package io.goalmanager.bench;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadInfo;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;

/**
 * Where a benchmark round's CPU time and allocation went, by kind of thread: the load generator (the
 * thread that runs the clients), the HTTP server's threads (selector, acceptor, workers, timer), the
 * goal threads, and the rest of the process (the collector, the JIT: not Java threads, so the process's
 * CPU time less the Java threads' sum). Read from the JVM's per-thread counters before and after a round,
 * so that neighbours on a loaded machine move it far less than a rate. A thread that ended during the
 * round is not counted (its time falls into "rest").
 */
final class CpuSplit {
    /** The kinds, in the order printed. */
    static final String[] KINDS = {"client", "server", "goals", "rest"};

    private final long clientThread;
    private final Map<Long, long[]> before;
    private final long processBefore;

    private CpuSplit(long clientThread) {
        this.clientThread = clientThread;
        this.processBefore = ServiceBench.processCpuNanos();
        this.before = readThreads();
    }

    /** Starts counting; the calling thread is the load generator. */
    static CpuSplit start() {
        return new CpuSplit(Thread.currentThread().getId());
    }

    /** CPU time (µs) and allocation (bytes) per goal since {@link #start}, by kind; {@code goals} above 0. */
    Map<String, double[]> perGoal(long goals) {
        Map<Long, long[]> after = readThreads();
        long process = ServiceBench.processCpuNanos() - processBefore;
        Map<String, double[]> out = new LinkedHashMap<>();
        for (String k : KINDS) {
            out.put(k, new double[2]);
        }
        long javaThreads = 0;
        for (ThreadInfo t : ManagementFactory.getThreadMXBean().dumpAllThreads(false, false)) {
            long[] a = after.get(t.getThreadId());
            if (a == null) {
                continue;
            }
            long[] b = before.getOrDefault(t.getThreadId(), new long[2]);
            long cpu = Math.max(0, a[0] - b[0]);
            long bytes = Math.max(0, a[1] - b[1]);
            javaThreads += cpu;
            double[] o = out.get(kind(t.getThreadId(), t.getThreadName()));
            o[0] += cpu / 1e3 / goals;
            o[1] += (double) bytes / goals;
        }
        out.get("rest")[0] += Math.max(0, process - javaThreads) / 1e3 / goals;
        return out;
    }

    private String kind(long id, String name) {
        if (id == clientThread) {
            return "client";
        }
        if (name.contains("-http-") || name.startsWith("bench-bare-jetty") || name.startsWith("bench-jdk")) {
            return "server";
        }
        if (name.contains("-goal")) {
            return "goals";
        }
        return "rest";
    }

    /** One line: {@code client 12.0 us 0 B, server ...}. */
    static String format(Map<String, double[]> split) {
        StringBuilder sb = new StringBuilder();
        for (Map.Entry<String, double[]> e : split.entrySet()) {
            if (sb.length() > 0) {
                sb.append(", ");
            }
            sb.append(String.format(Locale.ROOT, "%s %.1f us %.0f B", e.getKey(), e.getValue()[0], e.getValue()[1]));
        }
        return sb.toString();
    }

    private static Map<Long, long[]> readThreads() {
        com.sun.management.ThreadMXBean mx = (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
        long[] ids = mx.getAllThreadIds();
        long[] cpu = mx.getThreadCpuTime(ids);
        long[] bytes = mx.getThreadAllocatedBytes(ids);
        Map<Long, long[]> m = new HashMap<>();
        for (int i = 0; i < ids.length; i++) {
            if (cpu[i] >= 0) {
                m.put(ids[i], new long[] {cpu[i], Math.max(0, bytes[i])});
            }
        }
        return m;
    }
}
