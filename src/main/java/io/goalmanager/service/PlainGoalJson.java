package io.goalmanager.service;

import io.goalmanager.goal.GoalInfo;

import java.util.Arrays;

/**
 * The goal object written byte by byte when every text in it is plain ASCII (no quote, backslash,
 * control or non-ASCII character): then nothing needs escaping and the bytes are the ones Jackson
 * writes. It spares the Jackson generator made per answer (a twentieth of the service's request
 * handling in the service bench); other goals are written by {@link JsonViews#goalBytes} with one.
 */
final class PlainGoalJson {
    private byte[] buf = new byte[256];
    private int len;

    private PlainGoalJson() {
    }

    /** The goal object of {@code g} (same fields, order and values as the generator's), or null when a text is not plain. */
    static byte[] write(GoalInfo g) {
        if (!plain(g.goal()) || !plain(g.actor()) || !plain(g.failCondition())) {
            return null;
        }
        for (String step : g.plan()) {
            if (!plain(step)) {
                return null;
            }
        }
        PlainGoalJson w = new PlainGoalJson();
        w.raw("{\"id\":").number(g.id());
        w.raw(",\"goal\":").string(g.goal());
        w.raw(",\"actor\":").string(g.actor());
        w.raw(",\"type\":").string(g.type().name());
        w.raw(",\"status\":").string(g.status().name());
        w.raw(",\"actionStatus\":").string(g.actionStatus().name());
        w.raw(",\"failCondition\":").string(g.failCondition());
        w.raw(",\"submitted\":").time(g.submitted());
        w.raw(",\"started\":").time(g.started());
        w.raw(",\"ended\":").time(g.ended());
        if (!g.plan().isEmpty()) {
            w.raw(",\"plan\":[");
            for (int i = 0; i < g.plan().size(); i++) {
                if (i > 0) {
                    w.raw(",");
                }
                w.string(g.plan().get(i));
            }
            w.raw("]");
        }
        w.raw("}");
        return Arrays.copyOf(w.buf, w.len);
    }

    private static boolean plain(String s) {
        if (s == null) {
            return true;
        }
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            if (c < 0x20 || c > 0x7e || c == '"' || c == '\\') {
                return false;
            }
        }
        return true;
    }

    private PlainGoalJson raw(String ascii) {
        room(ascii.length());
        for (int i = 0; i < ascii.length(); i++) {
            buf[len++] = (byte) ascii.charAt(i);
        }
        return this;
    }

    private void string(String s) {
        if (s == null) {
            raw("null");
            return;
        }
        room(s.length() + 2);
        buf[len++] = '"';
        for (int i = 0; i < s.length(); i++) {
            buf[len++] = (byte) s.charAt(i);
        }
        buf[len++] = '"';
    }

    private void time(long millis) {
        if (millis > 0) {
            number(millis);
        } else {
            raw("null");
        }
    }

    private void number(long n) {
        if (n < 0) {
            raw(Long.toString(n)); // no id or time is negative; kept exact all the same
            return;
        }
        // the digits straight into the buffer: no string per number (an answer has four)
        int digits = 1;
        for (long v = n / 10; v > 0; v /= 10) {
            digits++;
        }
        room(digits);
        for (int i = len + digits - 1; i >= len; i--) {
            buf[i] = (byte) ('0' + n % 10);
            n /= 10;
        }
        len += digits;
    }

    private void room(int n) {
        if (len + n > buf.length) {
            buf = Arrays.copyOf(buf, Math.max(buf.length * 2, len + n));
        }
    }
}
