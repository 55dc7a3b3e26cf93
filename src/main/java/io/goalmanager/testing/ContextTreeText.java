package io.goalmanager.testing;

import io.goalmanager.execution.ContextRecord;

import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * A goal's context tree as indented text, one node a line: what ran, how it ended, why it failed
 * and with which values. Bounded, so that a goal that looped or recursed deeply still gives a
 * message one can read.
 */
final class ContextTreeText {
    /** Lines written at most; the rest is counted. */
    static final int MAX_NODES = 300;

    private ContextTreeText() {
    }

    static String render(ContextRecord root, String indent) {
        return render(root, null, indent);
    }

    /**
     * The tree; {@code rootLine}, when given, replaces the root's own line (a goal's root record
     * is ended a moment after the goal is: a run read right after its end says how it ended).
     */
    static String render(ContextRecord root, String rootLine, String indent) {
        StringBuilder sb = new StringBuilder();
        int[] written = {0};
        int[] skipped = {0};
        if (rootLine == null) {
            node(sb, root, indent, written, skipped);
        } else {
            written[0]++;
            sb.append(indent).append(rootLine).append('\n');
            for (ContextRecord c : root.getChildren()) {
                node(sb, c, indent + "  ", written, skipped);
            }
        }
        if (skipped[0] > 0) {
            sb.append(indent).append("... ").append(skipped[0]).append(" more nodes not shown\n");
        }
        return sb.toString();
    }

    private static void node(StringBuilder sb, ContextRecord r, String indent, int[] written, int[] skipped) {
        if (written[0] >= MAX_NODES) {
            skipped[0] += 1 + count(r);
            return;
        }
        written[0]++;
        sb.append(indent).append(line(r)).append('\n');
        if (r.getDroppedChildren() > 0) {
            sb.append(indent).append("  (").append(r.getDroppedChildren()).append(" earlier steps not kept)\n");
        }
        for (ContextRecord c : r.getChildren()) {
            node(sb, c, indent + "  ", written, skipped);
        }
    }

    private static int count(ContextRecord r) {
        int n = 0;
        for (ContextRecord c : r.getChildren()) {
            n += 1 + count(c);
        }
        return n;
    }

    /** {@code pickUp(self,mug)  FAIL_PRECONDITIONS  not(on(table,mug))  {?object=mug}  12 ms}. */
    static String line(ContextRecord r) {
        StringBuilder sb = new StringBuilder();
        switch (r.getKind()) {
            case GOAL -> sb.append("goal ");
            case ASYNC -> sb.append("async ");
            case OBSERVATION -> sb.append("observe ");
            case PLAN, ACTION -> { }
            default -> { }
        }
        sb.append(r.getText()).append("  ").append(r.getStatus());
        if (r.getFailCondition() != null) {
            sb.append("  ").append(r.getFailCondition());
        }
        Map<String, String> b = r.getBindings();
        if (!b.isEmpty()) {
            sb.append("  {");
            boolean first = true;
            for (Map.Entry<String, String> e : b.entrySet()) {
                sb.append(first ? "" : ", ").append(e.getKey()).append('=').append(e.getValue());
                first = false;
            }
            sb.append('}');
        }
        long end = r.getEnded() != 0 ? r.getEnded() : System.currentTimeMillis();
        sb.append("  ").append(Math.max(0, end - r.getStarted())).append(" ms");
        if (r.getEnded() == 0 && r.getKind() != ContextRecord.Kind.GOAL) {
            sb.append(" (running)");
        }
        return sb.toString();
    }

    /** Log lines shown at most: the last ones, which lead to the failure. */
    static final int MAX_LOG_LINES = 200;

    /** The log lines as a block, or a line saying there were none. */
    static String logs(List<LogLine> lines, String indent) {
        if (lines.isEmpty()) {
            return indent + "(none)\n";
        }
        StringBuilder sb = new StringBuilder();
        int skip = Math.max(0, lines.size() - MAX_LOG_LINES);
        if (skip > 0) {
            sb.append(indent).append("... ").append(skip).append(" earlier lines not shown\n");
        }
        for (LogLine l : lines.subList(skip, lines.size())) {
            sb.append(indent).append(String.format(Locale.ROOT, "%-5s ", l.level())).append(l.message()).append('\n');
        }
        return sb.toString();
    }
}
