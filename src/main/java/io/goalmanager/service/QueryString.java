package io.goalmanager.service;

import java.net.URLDecoder;
import java.nio.charset.StandardCharsets;
import java.util.Collections;
import java.util.HashMap;
import java.util.Map;

/**
 * A request's query string ({@code wait=1000&limit=5}): its parameters, decoded; the first of a
 * repeated name wins. A query string with nothing encoded in it (no {@code %}, no {@code +}: the
 * common {@code wait=30000}) is kept as it is and scanned when a parameter is asked for, so that
 * most requests build no map (a request asks for one or two names); one with escapes is decoded
 * at once, so that a malformed escape is a 400 before the request is routed.
 */
final class QueryString {
    private static final QueryString EMPTY = new QueryString(null, Map.of());

    private final String plain;
    private final Map<String, String> decoded;

    private QueryString(String plain, Map<String, String> decoded) {
        this.plain = plain;
        this.decoded = decoded;
    }

    /** The query string {@code raw} (null or empty: none). 400 when a parameter cannot be decoded. */
    static QueryString parse(String raw) {
        if (raw == null || raw.isEmpty()) {
            return EMPTY;
        }
        if (raw.indexOf('%') < 0 && raw.indexOf('+') < 0) {
            return new QueryString(raw, null);
        }
        return new QueryString(null, decodeAll(raw));
    }

    /** The value of parameter {@code name} ({@code ""} when it has no {@code =}), or null. */
    String get(String name) {
        if (plain == null) {
            return decoded.get(name);
        }
        String raw = plain;
        int start = 0;
        while (start <= raw.length()) {
            int end = raw.indexOf('&', start);
            if (end < 0) {
                end = raw.length();
            }
            int n = name.length();
            if (end - start >= n && raw.startsWith(name, start)) {
                if (start + n == end) {
                    return "";
                }
                if (raw.charAt(start + n) == '=') {
                    return raw.substring(start + n + 1, end);
                }
            }
            start = end + 1;
        }
        return null;
    }

    /** Every parameter (for tests and messages). */
    Map<String, String> asMap() {
        if (plain == null) {
            return Collections.unmodifiableMap(decoded);
        }
        return decodeAll(plain);
    }

    /** Every {@code &}-separated parameter of {@code raw}, decoded; the first of a name wins. */
    private static Map<String, String> decodeAll(String raw) {
        Map<String, String> out = new HashMap<>();
        int start = 0;
        while (start <= raw.length()) {
            int end = raw.indexOf('&', start);
            if (end < 0) {
                end = raw.length();
            }
            if (end > start) {
                put(out, raw.substring(start, end));
            }
            start = end + 1;
        }
        return out;
    }

    private static void put(Map<String, String> out, String part) {
        int eq = part.indexOf('=');
        String k = eq < 0 ? part : part.substring(0, eq);
        String v = eq < 0 ? "" : part.substring(eq + 1);
        if (part.indexOf('%') < 0 && part.indexOf('+') < 0) {
            out.putIfAbsent(k, v); // nothing to decode: the decoder would return it unchanged
            return;
        }
        try {
            out.putIfAbsent(URLDecoder.decode(k, StandardCharsets.UTF_8), URLDecoder.decode(v, StandardCharsets.UTF_8));
        } catch (IllegalArgumentException e) {
            throw ApiError.badRequest("malformed query parameter '" + part + "': " + e.getMessage());
        }
    }
}
