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
    // "00" to "99": two digits per division
    private static final byte[] DIGIT_PAIRS = new byte[200];

    static {
        for (int i = 0; i < 100; i++) {
            DIGIT_PAIRS[2 * i] = (byte) ('0' + i / 10);
            DIGIT_PAIRS[2 * i + 1] = (byte) ('0' + i % 10);
        }
    }

    private byte[] buf; // null while measuring: the first pass only counts the bytes
    private int len;
    private long lastTime = -1;
    private int lastTimeAt;
    private int lastTimeLength;

    private PlainGoalJson() {
    }

    /** {@code {"id":7,"status":"PENDING"}}: the answer of {@code POST /goals}, without a string on the way. */
    static byte[] submitted(long id, String status) {
        PlainGoalJson w = new PlainGoalJson();
        for (int pass = 0; pass < 2; pass++) {
            if (pass == 1) {
                w.buf = new byte[w.len];
                w.len = 0;
            }
            w.raw("{\"id\":").number(id).raw(",\"status\":").string(status);
            w.raw("}");
        }
        return w.buf;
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
        // measured first, then written into an array of that size: no buffer to grow and copy
        PlainGoalJson w = new PlainGoalJson();
        w.goal(g);
        w.buf = new byte[w.len];
        w.len = 0;
        w.lastTime = -1;
        w.goal(g);
        return w.len == w.buf.length ? w.buf : Arrays.copyOf(w.buf, w.len);
    }

    private void goal(GoalInfo g) {
        raw("{\"id\":").number(g.id());
        raw(",\"goal\":").string(g.goal());
        raw(",\"actor\":").string(g.actor());
        raw(",\"type\":").string(g.type().name());
        raw(",\"status\":").string(g.status().name());
        raw(",\"actionStatus\":").string(g.actionStatus().name());
        raw(",\"failCondition\":").string(g.failCondition());
        raw(",\"submitted\":").time(g.submitted());
        raw(",\"started\":").time(g.started());
        raw(",\"ended\":").time(g.ended());
        if (!g.plan().isEmpty()) {
            raw(",\"plan\":[");
            for (int i = 0; i < g.plan().size(); i++) {
                if (i > 0) {
                    raw(",");
                }
                string(g.plan().get(i));
            }
            raw("]");
        }
        raw("}");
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
        if (buf == null) {
            len += ascii.length(); // measuring
            return this;
        }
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
        if (buf == null) {
            len += s.length() + 2;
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
        if (millis <= 0) {
            raw("null");
        } else if (millis == lastTime) {
            // a quick goal's times fall in one millisecond: the digits already written are copied
            if (buf == null) {
                len += lastTimeLength;
                return;
            }
            room(lastTimeLength);
            System.arraycopy(buf, lastTimeAt, buf, len, lastTimeLength);
            len += lastTimeLength;
        } else {
            lastTime = millis;
            lastTimeAt = len;
            number(millis);
            lastTimeLength = len - lastTimeAt;
        }
    }

    /** The digits of {@code n} straight into the buffer, two at a time: no string per number. */
    private PlainGoalJson number(long n) {
        if (n < 0) {
            return raw(Long.toString(n)); // no id or time is negative; kept exact all the same
        }
        int digits = digits(n);
        if (buf == null) {
            len += digits;
            return this;
        }
        room(digits);
        int i = len + digits;
        while (n >= 100) {
            int pair = (int) (n % 100);
            n /= 100;
            buf[--i] = DIGIT_PAIRS[2 * pair + 1];
            buf[--i] = DIGIT_PAIRS[2 * pair];
        }
        if (n >= 10) {
            buf[--i] = DIGIT_PAIRS[2 * (int) n + 1];
            buf[--i] = DIGIT_PAIRS[2 * (int) n];
        } else {
            buf[--i] = (byte) ('0' + n);
        }
        len += digits;
        return this;
    }

    private static int digits(long n) {
        int d = 1;
        for (long p = 10; d < 19 && n >= p; p *= 10) {
            d++;
        }
        return d;
    }

    private void room(int n) {
        if (len + n > buf.length) {
            buf = Arrays.copyOf(buf, Math.max(buf.length * 2, len + n));
        }
    }
}
