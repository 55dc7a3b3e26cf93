package io.goalmanager.bench;

import java.io.PrintStream;
import java.util.Arrays;
import java.util.Locale;

/** Prints benchmark figures as {@code name: value unit} lines, and the statistics they come from. */
public final class Report {
    private final PrintStream out;

    /** A report printing to {@code out}. */
    public Report(PrintStream out) {
        this.out = out;
    }

    /** Prints one figure with three significant digits (more for large values). */
    public void line(String name, double value, String unit) {
        out.println(name + ": " + format(value) + " " + unit);
        out.flush();
    }

    /** A free-text comment line (starts with {@code #}, so parsers of figures can skip it). */
    public void note(String text) {
        out.println("# " + text);
        out.flush();
    }

    static String format(double v) {
        if (v == 0 || Double.isNaN(v) || Double.isInfinite(v)) {
            return String.valueOf(v);
        }
        double a = Math.abs(v);
        if (a >= 100) {
            return String.format(Locale.ROOT, "%.0f", v);
        }
        if (a >= 0.01) {
            return String.format(Locale.ROOT, "%.3g", v);
        }
        return String.format(Locale.ROOT, "%.2e", v);
    }

    /** The median of the samples (the array is sorted in place). */
    public static double median(double[] samples) {
        Arrays.sort(samples);
        int n = samples.length;
        return n % 2 == 1 ? samples[n / 2] : (samples[n / 2 - 1] + samples[n / 2]) / 2;
    }
}
