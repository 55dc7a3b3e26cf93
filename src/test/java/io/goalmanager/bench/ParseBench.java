package io.goalmanager.bench;

import io.goalmanager.asl.AslLoader;
import io.goalmanager.asl.LoadResult;
import io.goalmanager.db.OperatorDatabase;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Random;

/**
 * The {@code parse} benchmark ({@code bin/bench parse}): how fast the ASL loader turns script text
 * into action definitions, and how long a file with errors takes to be reported.
 *
 * <p>It generates a corpus of about 50,000 lines of varied ASL in memory (files of about 500
 * lines, like real script libraries), warms the JIT up, then loads the corpus several times and
 * prints the median throughput; then it loads a 500-line file holding several syntax and semantic
 * errors and prints the median time. Targets: at least 100,000 lines/s, and under 50 ms for the
 * error file. Output lines:
 *
 * <pre>
 * parse.lines_per_second: N lines/s
 * parse.error_file_500_lines: X ms
 * parse.ratio_vs_target: ...
 * </pre>
 */
public final class ParseBench {
    /** Throughput target in lines per second. */
    public static final double TARGET_LINES_PER_SECOND = 100_000;
    /** Time budget in milliseconds for loading the 500-line file with errors. */
    public static final double TARGET_ERROR_FILE_MS = 50;

    private static final int CORPUS_LINES = 50_000;
    private static final int FILE_LINES = 500;

    private ParseBench() {
    }

    /** Runs the benchmark and prints its figures. Optional argument: the number of measured runs. */
    public static void main(String[] args) {
        int runs = args.length > 0 ? Integer.parseInt(args[0]) : 7;
        AslLoader loader = new AslLoader(null, OperatorDatabase.standard()::has);
        List<String> corpus = corpus(new Random(20230206L), CORPUS_LINES, FILE_LINES);
        long lines = 0;
        for (String f : corpus) {
            lines += lineCount(f);
        }
        String errorFile = errorFile(new Random(7L));
        checkCorpus(loader, corpus, errorFile);

        // warm-up: the JIT needs a few passes before the numbers mean anything
        long warmUntil = System.nanoTime() + 3_000_000_000L;
        for (int i = 0; i < 3 || System.nanoTime() < warmUntil; i++) {
            loadAll(loader, corpus);
            loader.load(errorFile, "errors.asl");
            if (i > 30) {
                break;
            }
        }

        // wall time is the figure; CPU time of this thread is printed too, since on a busy machine
        // the wall time also measures the other processes
        ThreadMXBean threads = ManagementFactory.getThreadMXBean();
        boolean cpu = threads.isCurrentThreadCpuTimeSupported();
        double[] rates = new double[runs];
        double[] cpuRates = new double[runs];
        for (int r = 0; r < runs; r++) {
            long c0 = cpu ? threads.getCurrentThreadCpuTime() : 0;
            long t0 = System.nanoTime();
            loadAll(loader, corpus);
            long t1 = System.nanoTime();
            long c1 = cpu ? threads.getCurrentThreadCpuTime() : 0;
            rates[r] = lines / ((t1 - t0) / 1e9);
            cpuRates[r] = cpu ? lines / ((c1 - c0) / 1e9) : Double.NaN;
        }
        double[] errorMs = new double[Math.max(runs, 15)];
        double[] errorCpuMs = new double[errorMs.length];
        for (int r = 0; r < errorMs.length; r++) {
            long c0 = cpu ? threads.getCurrentThreadCpuTime() : 0;
            long t0 = System.nanoTime();
            LoadResult res = loader.load(errorFile, "errors.asl");
            long t1 = System.nanoTime();
            long c1 = cpu ? threads.getCurrentThreadCpuTime() : 0;
            if (res.ok()) {
                throw new IllegalStateException("the error file loaded without errors");
            }
            errorMs[r] = (t1 - t0) / 1e6;
            errorCpuMs[r] = cpu ? (c1 - c0) / 1e6 : Double.NaN;
        }
        double rate = median(rates);
        double ms = median(errorMs);
        System.out.printf(Locale.ROOT, "parse.lines_per_second: %.0f lines/s%n", rate);
        System.out.printf(Locale.ROOT, "parse.error_file_500_lines: %.2f ms%n", ms);
        System.out.printf(Locale.ROOT,
                "parse.ratio_vs_target: lines_per_second %.2fx of %.0f lines/s (%s), error_file %.2fx of %.0f ms budget (%s)%n",
                rate / TARGET_LINES_PER_SECOND, TARGET_LINES_PER_SECOND, rate >= TARGET_LINES_PER_SECOND ? "met" : "MISSED",
                ms / TARGET_ERROR_FILE_MS, TARGET_ERROR_FILE_MS, ms < TARGET_ERROR_FILE_MS ? "met" : "MISSED");
        System.out.printf(Locale.ROOT, "parse.lines_per_cpu_second: %.0f lines/s (CPU time of the loading thread)%n",
                median(cpuRates));
        System.out.printf(Locale.ROOT, "parse.error_file_500_lines_cpu: %.2f ms (CPU time)%n", median(errorCpuMs));
        System.out.printf(Locale.ROOT, "parse.corpus: %d files, %d lines, %d measured runs, %d processors%n",
                corpus.size(), lines, runs, Runtime.getRuntime().availableProcessors());
    }

    private static void loadAll(AslLoader loader, List<String> corpus) {
        for (int i = 0; i < corpus.size(); i++) {
            loader.load(corpus.get(i), "bench" + i + ".asl");
        }
    }

    /** The corpus must load cleanly, or the benchmark would measure error recovery instead. */
    private static void checkCorpus(AslLoader loader, List<String> corpus, String errorFile) {
        for (int i = 0; i < corpus.size(); i++) {
            LoadResult r = loader.load(corpus.get(i), "bench" + i + ".asl");
            if (!r.ok()) {
                throw new IllegalStateException("generated file " + i + " does not load: " + r.errors());
            }
        }
        long errors = loader.load(errorFile, "errors.asl").errors().size();
        if (errors < 3) {
            throw new IllegalStateException("the error file should hold several errors, has " + errors);
        }
    }

    static double median(double[] values) {
        double[] v = values.clone();
        Arrays.sort(v);
        int n = v.length;
        return n % 2 == 1 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
    }

    static int lineCount(String s) {
        int n = 1;
        for (int i = 0; i < s.length(); i++) {
            if (s.charAt(i) == '\n') {
                n++;
            }
        }
        return s.endsWith("\n") ? n - 1 : n;
    }

    // ---------------------------------------------------------------- corpus

    /** Files of about {@code fileLines} lines until {@code totalLines} are reached. */
    public static List<String> corpus(Random rnd, int totalLines, int fileLines) {
        List<String> files = new ArrayList<>();
        int total = 0;
        int n = 0;
        while (total < totalLines) {
            StringBuilder sb = new StringBuilder();
            sb.append("// generated benchmark script ").append(n).append('\n');
            sb.append("import java.util.List;\nimport java.lang.String as Text;\n\n");
            int a = 0;
            while (lineCount(sb.toString()) < fileLines) {
                action(rnd, sb, "f" + n + "a" + a++);
                sb.append('\n');
            }
            String f = sb.toString();
            files.add(f);
            total += lineCount(f);
            n++;
        }
        return files;
    }

    /** A 500-line file with a handful of syntax and semantic errors spread over it. */
    public static String errorFile(Random rnd) {
        String base = corpus(rnd, FILE_LINES + 80, FILE_LINES + 80).get(0);
        String[] lines = base.split("\n", -1);
        List<String> out = new ArrayList<>(Arrays.asList(lines));
        // semantic errors: an unknown type, an unknown status, an unknown setting
        insertAfterBody(out, 40, "    NoSuchType !broken;");
        insertAfterBody(out, 150, "    exit(FAIL_NOPE);");
        insertAfterBody(out, 260, "    speed = 3;");
        // syntax errors: a missing ';', an unclosed parenthesis, a stray character
        insertAfterBody(out, 330, "    op:log(\"info\", \"no semicolon\")");
        insertAfterBody(out, 400, "    act:move(?x, (;");
        insertAfterBody(out, 450, "    #");
        while (out.size() > FILE_LINES) {
            out.remove(out.size() - 1);
        }
        // keep the file whole: drop a cut-off last action
        int last = out.size() - 1;
        while (last > 0 && !out.get(last).equals("}")) {
            out.remove(last--);
        }
        while (out.size() < FILE_LINES) {
            out.add("// end of file");
        }
        return String.join("\n", out) + "\n";
    }

    /** Inserts a line just after the first statement line at or after {@code near}. */
    private static void insertAfterBody(List<String> lines, int near, String text) {
        for (int i = Math.min(near, lines.size() - 1); i < lines.size(); i++) {
            if (lines.get(i).startsWith("    op:log(")) {
                lines.add(i + 1, text);
                return;
            }
        }
        lines.add(text);
    }

    private static final String[] OBJECTS = {"mug", "cup", "box", "ball", "plate", "tool", "screw", "caddy"};
    private static final String[] PLACES = {"table", "shelf", "kitchen", "hall", "dock", "bench", "tray"};
    private static final String[] STATUSES = {"FAIL_PRECONDITIONS", "FAIL_POSTCONDITIONS", "FAIL_OVERALLCONDITIONS", "FAIL"};

    private static String pick(Random rnd, String[] from) {
        return from[rnd.nextInt(from.length)];
    }

    /** One action script with a mix of the constructs real libraries use. */
    private static void action(Random rnd, StringBuilder sb, String name) {
        String obj = pick(rnd, OBJECTS);
        String place = pick(rnd, PLACES);
        boolean returns = rnd.nextInt(4) == 0;
        sb.append("/**\n * ?actor handles ?").append(obj).append(" at ?place\n */\n");
        sb.append(returns ? "(java.lang.Integer ?count) = " : "() = ").append(name)
                .append("[\"?actor moves ?").append(obj).append(" to ?place\"](Symbol ?").append(obj)
                .append(":physobj, Symbol ?place = ").append(place).append(", double ?speed = 0.").append(1 + rnd.nextInt(9))
                .append(") {\n");
        sb.append("    Symbol !arm = \"arm:arm\";\n");
        sb.append("    java.lang.Integer !tries = 0;\n");
        sb.append("    Predicate !failCond;\n");
        sb.append("    List !items;\n");
        if (rnd.nextBoolean()) {
            sb.append("    benefit = ").append(rnd.nextInt(10)).append(".0;\n");
            sb.append("    cost = ").append(rnd.nextInt(5)).append(".5;\n");
        }
        sb.append("\n    conditions : {\n");
        sb.append("        pre : free(?actor);\n");
        sb.append("        pre infer : at(?").append(obj).append(", ").append(place).append(");\n");
        if (rnd.nextBoolean()) {
            sb.append("        or : {\n            pre : reachable(?actor, ?place);\n            pre obs : near(?actor, ?place);\n        }\n");
        }
        sb.append("        overall : ~blocked(?actor);\n");
        sb.append("    }\n");
        sb.append("    effects : {\n");
        sb.append("        success : at(?").append(obj).append(", ?place);\n");
        sb.append("        success : not(at(?").append(obj).append(", ").append(place).append("));\n");
        sb.append("        failure infer : dropped(?").append(obj).append(");\n");
        sb.append("    }\n");
        if (rnd.nextInt(3) == 0) {
            sb.append("    locks : motionLock;\n");
        }
        sb.append('\n');
        sb.append("    op:log(\"debug\", \"[").append(name).append("] moving ?").append(obj).append(" to ?place\");\n");
        int steps = 2 + rnd.nextInt(4);
        for (int s = 0; s < steps; s++) {
            statement(rnd, sb, obj, "    ");
        }
        if (returns) {
            sb.append("    ?count = op:size(!items);\n");
        }
        sb.append("}\n");
    }

    private static void statement(Random rnd, StringBuilder sb, String obj, String in) {
        switch (rnd.nextInt(9)) {
            case 0:
                sb.append(in).append("if (act:canReach(?actor, ?").append(obj).append(") && ~op:isNull(!arm)) {\n");
                sb.append(in).append("    act:graspObject(?").append(obj).append(", !arm);\n");
                sb.append(in).append("} elseif (op:gt(!tries, 3)) {\n");
                sb.append(in).append("    !failCond = op:invokeStaticMethod(\"io.goalmanager.fol.Fol\", \"parsePredicate\", \"not(reach(?actor))\");\n");
                sb.append(in).append("    exit(FAIL, !failCond);\n");
                sb.append(in).append("} else {\n");
                sb.append(in).append("    op:log(\"info\", \"cannot reach ?").append(obj).append(" yet\");\n");
                sb.append(in).append("}\n");
                break;
            case 1:
                sb.append(in).append("for (!i = 0; !i lt ").append(2 + rnd.nextInt(8)).append("; !i++) {\n");
                sb.append(in).append("    ?actor.act:moveToRelative(up, !arm, ?speed);\n");
                sb.append(in).append("    !tries = op:++(!tries);\n");
                sb.append(in).append("}\n");
                break;
            case 2:
                sb.append(in).append("try {\n");
                sb.append(in).append("    act:approach(?place);\n");
                sb.append(in).append("    act:lookAt(?").append(obj).append(");\n");
                sb.append(in).append("} catch (").append(pick(rnd, STATUSES)).append(", !e) {\n");
                sb.append(in).append("    op:log(\"warn\", \"approach failed: !e\");\n");
                sb.append(in).append("    act:stopMoving();\n");
                sb.append(in).append("} finally {\n");
                sb.append(in).append("    act:resumeCapture();\n");
                sb.append(in).append("}\n");
                break;
            case 3:
                sb.append(in).append("!items = op:newArrayList(\"io.goalmanager.fol.Symbol\");\n");
                sb.append(in).append("op:add(!items, ?").append(obj).append(");\n");
                sb.append(in).append("foreach (!item : !items) {\n");
                sb.append(in).append("    op:log(\"debug\", \"item !item\");\n");
                sb.append(in).append("}\n");
                break;
            case 4:
                sb.append(in).append("while (~act:isAt(?actor, ?place)) {\n");
                sb.append(in).append("    act:stepToward(?place, 0.25);\n");
                sb.append(in).append("    op:sleep(").append(50 + rnd.nextInt(200)).append(");\n");
                sb.append(in).append("}\n");
                break;
            case 5:
                sb.append(in).append("java.lang.Long !job = async {\n");
                sb.append(in).append("    act:trackObject(?").append(obj).append(");\n");
                sb.append(in).append("};\n");
                sb.append(in).append("ActionStatus !st = join(!job, ").append(500 + rnd.nextInt(2000)).append(");\n");
                break;
            case 6:
                sb.append(in).append("(!x, !y) = act:getPosition(?").append(obj).append(");\n");
                sb.append(in).append("!tries = op:+(!tries, 1);\n");
                break;
            case 7:
                sb.append(in).append("// check the belief before moving on\n");
                sb.append(in).append("if (goal:at(?").append(obj).append(", ?place)) {\n");
                sb.append(in).append("    return;\n");
                sb.append(in).append("}\n");
                break;
            default:
                sb.append(in).append("robot").append(rnd.nextInt(3)).append(".act:say(\"I moved the ?").append(obj)
                        .append(" \\\"carefully\\\"\");\n");
                sb.append(in).append("tsc:setSpeed(?speed, 1.5f, 3l);\n");
                break;
        }
    }
}
