package io.goalmanager.bench;

import java.lang.management.ManagementFactory;
import java.lang.reflect.Method;

/** Bytes allocated by the whole JVM so far (every thread, ended ones included where the JDK counts them), and its CPU time. */
final class Allocation {
    private static final com.sun.management.ThreadMXBean THREADS =
            (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
    /** {@code getTotalThreadAllocatedBytes()}: newer than the Java 17 API the project compiles against. */
    private static final Method TOTAL = find();

    private Allocation() {
    }

    private static Method find() {
        try {
            Method m = com.sun.management.ThreadMXBean.class.getMethod("getTotalThreadAllocatedBytes");
            return (long) m.invoke(THREADS) >= 0 ? m : null;
        } catch (ReflectiveOperationException | RuntimeException e) {
            return null;
        }
    }

    /** CPU time of the whole process so far, in ns (every thread: steadier than wall time on a loaded machine). */
    static long processCpuNanos() {
        java.lang.management.OperatingSystemMXBean os = ManagementFactory.getOperatingSystemMXBean();
        return os instanceof com.sun.management.OperatingSystemMXBean
                ? ((com.sun.management.OperatingSystemMXBean) os).getProcessCpuTime() : -1;
    }

    /** The total so far; without the JDK's counter, the sum over the live threads (ended ones missing). */
    static long total() {
        if (TOTAL != null) {
            try {
                return (long) TOTAL.invoke(THREADS);
            } catch (ReflectiveOperationException e) {
                // fall through
            }
        }
        long sum = 0;
        for (long b : THREADS.getThreadAllocatedBytes(THREADS.getAllThreadIds())) {
            sum += Math.max(0, b);
        }
        return sum;
    }

    /** The process's minor page faults so far (Linux), or -1: first touches of memory the JVM committed. */
    static long minorFaults() {
        try {
            String stat = java.nio.file.Files.readString(java.nio.file.Path.of("/proc/self/stat"));
            // fields after the command name in parentheses: state ppid pgrp session tty tpgid flags minflt
            String[] f = stat.substring(stat.lastIndexOf(')') + 2).split(" ");
            return Long.parseLong(f[7]);
        } catch (java.io.IOException | RuntimeException e) {
            return -1;
        }
    }
}
