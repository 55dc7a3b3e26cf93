package io.goalmanager.bench;

import java.util.Arrays;
import java.util.Locale;

/** Helpers shared by the benchmarks: medians and the {@code name: value unit} output lines. */
final class BenchUtil {
    private BenchUtil() {
    }

    static double median(double[] xs) {
        double[] s = xs.clone();
        Arrays.sort(s);
        int n = s.length;
        return n % 2 == 1 ? s[n / 2] : (s[n / 2 - 1] + s[n / 2]) / 2;
    }

    /** Prints one result line: {@code name: value unit}. */
    static void print(String name, double value, String unit) {
        String v = value >= 100 ? String.format(Locale.ROOT, "%.0f", value)
                : value >= 1 ? String.format(Locale.ROOT, "%.2f", value) : String.format(Locale.ROOT, "%.4f", value);
        System.out.println(name + ": " + v + " " + unit);
        System.out.flush();
    }
}
