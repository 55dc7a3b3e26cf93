package io.goalmanager.service;

import java.nio.charset.StandardCharsets;

/**
 * The body of {@code POST /goals} in its common shape, read without a JSON tree: one object with a
 * {@code "goal"} string and maybe a {@code "type"} string, each at most once, plain ASCII without
 * escapes, only white space around. Anything else (escapes, other bytes, other fields or values,
 * malformed JSON) is not read here: the caller reads it as a tree, which gives the exact 400 messages.
 * The tree cost a sixth of the service's request handling in the service bench.
 */
final class SubmitBody {
    final String goal;
    /** Null when the body has no {@code "type"}. */
    final String type;

    private SubmitBody(String goal, String type) {
        this.goal = goal;
        this.type = type;
    }

    /** The two fields, or null when the body is not in the common shape. */
    static SubmitBody parse(byte[] b) {
        int i = skipSpace(b, 0);
        if (i >= b.length || b[i] != '{') {
            return null;
        }
        String goal = null;
        String type = null;
        i++;
        while (true) {
            i = skipSpace(b, i);
            int nameEnd = stringEnd(b, i);
            if (nameEnd < 0) {
                return null;
            }
            boolean isGoal = field(b, i, nameEnd, "goal");
            if (!isGoal && !field(b, i, nameEnd, "type")) {
                return null;
            }
            i = skipSpace(b, nameEnd);
            if (i >= b.length || b[i] != ':') {
                return null;
            }
            i = skipSpace(b, i + 1);
            int valueEnd = stringEnd(b, i);
            if (valueEnd < 0) {
                return null;
            }
            String value = new String(b, i + 1, valueEnd - i - 2, StandardCharsets.US_ASCII);
            if (isGoal) {
                if (goal != null) {
                    return null;
                }
                goal = value;
            } else {
                if (type != null) {
                    return null;
                }
                type = value;
            }
            i = skipSpace(b, valueEnd);
            if (i >= b.length) {
                return null;
            }
            if (b[i] == '}') {
                break;
            }
            if (b[i] != ',') {
                return null;
            }
            i++;
        }
        if (skipSpace(b, i + 1) != b.length || goal == null) {
            return null;
        }
        return new SubmitBody(goal, type);
    }

    private static int skipSpace(byte[] b, int i) {
        while (i < b.length && (b[i] == ' ' || b[i] == '\n' || b[i] == '\r' || b[i] == '\t')) {
            i++;
        }
        return i;
    }

    /** The index after the closing quote of a plain string starting at {@code i}, or -1. */
    private static int stringEnd(byte[] b, int i) {
        if (i >= b.length || b[i] != '"') {
            return -1;
        }
        for (int j = i + 1; j < b.length; j++) {
            byte c = b[j];
            if (c == '"') {
                return j + 1;
            }
            if (c < 0x20 || c > 0x7e || c == '\\') {
                return -1; // escapes, control characters, non-ASCII: the tree reads (and checks) them
            }
        }
        return -1;
    }

    private static boolean field(byte[] b, int start, int end, String name) {
        if (end - start - 2 != name.length()) {
            return false;
        }
        for (int k = 0; k < name.length(); k++) {
            if (b[start + 1 + k] != name.charAt(k)) {
                return false;
            }
        }
        return true;
    }
}
