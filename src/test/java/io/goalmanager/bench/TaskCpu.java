package io.goalmanager.bench;

import java.io.IOException;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.Map;

/**
 * The CPU time of every thread of the process, native ones included (the collector's, the JIT
 * compilers'), from Linux's {@code /proc/self/task/N/schedstat} (nanoseconds, where the process's CPU
 * clock moves in 10 ms steps), summed by kind of thread: the thread that started counting (the
 * submitter), the goal threads, the JIT compilers, the collector, the rest. A thread that ended in
 * between is not counted; on other systems it reads nothing.
 */
final class TaskCpu {
    /** The kinds, in the order printed. */
    static final String[] KINDS = {"submitter", "goals", "jit", "gc", "rest"};

    private final String self;
    private final Map<String, long[]> before;

    private TaskCpu() {
        this.self = selfTask();
        this.before = read();
    }

    /** Starts counting; the calling thread is the submitter. */
    static TaskCpu start() {
        return new TaskCpu();
    }

    /** Nanoseconds of CPU time by kind since {@link #start}, in the order of {@link #KINDS}. */
    long[] since() {
        Map<String, long[]> after = read();
        long[] out = new long[KINDS.length];
        for (Map.Entry<String, long[]> e : after.entrySet()) {
            long[] b = before.get(e.getKey());
            long ns = e.getValue()[0] - (b == null ? 0 : b[0]);
            out[(int) e.getValue()[1]] += Math.max(0, ns);
        }
        return out;
    }

    private String selfTask() {
        try {
            // /proc/thread-self names the calling thread's task directory
            return Path.of("/proc/thread-self").toRealPath().getFileName().toString();
        } catch (IOException | RuntimeException e) {
            return "";
        }
    }

    private int kind(String task, String name) {
        if (task.equals(self)) {
            return 0;
        }
        if (name.contains("-goal") || name.startsWith("ForkJoinPool")) {
            return 1; // goal threads; on JDK 21+ the virtual goal threads' carriers
        }
        if (name.contains("CompilerThre")) {
            return 2;
        }
        if (name.startsWith("GC Thread") || name.startsWith("G1 ") || name.startsWith("VM Thread")) {
            return 3; // the collector's workers, concurrent threads and its safepoints
        }
        return 4;
    }

    private Map<String, long[]> read() {
        Map<String, long[]> m = new HashMap<>();
        Path tasks = Path.of("/proc/self/task");
        if (!Files.isDirectory(tasks)) {
            return m;
        }
        try (DirectoryStream<Path> ds = Files.newDirectoryStream(tasks)) {
            for (Path t : ds) {
                try {
                    String stat = Files.readString(t.resolve("schedstat"));
                    String comm = Files.readString(t.resolve("comm")).trim();
                    long ns = Long.parseLong(stat.substring(0, stat.indexOf(' ')));
                    String id = t.getFileName().toString();
                    m.put(id, new long[] {ns, kind(id, comm)});
                } catch (IOException | RuntimeException e) {
                    // the thread ended while being read
                }
            }
        } catch (IOException e) {
            return m;
        }
        return m;
    }

    /** One line: {@code submitter 1.20 us, goals ...} per goal. */
    static String format(double[] usPerGoal) {
        StringBuilder sb = new StringBuilder();
        double sum = 0;
        for (int i = 0; i < KINDS.length; i++) {
            sb.append(i == 0 ? "" : ", ").append(KINDS[i]).append(' ')
                    .append(String.format(java.util.Locale.ROOT, "%.2f", usPerGoal[i]));
            sum += usPerGoal[i];
        }
        return sb.append(String.format(java.util.Locale.ROOT, " (sum %.2f) us per goal", sum)).toString();
    }
}
