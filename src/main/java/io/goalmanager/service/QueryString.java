package io.goalmanager.service;

import java.net.URLDecoder;
import java.nio.charset.StandardCharsets;
import java.util.HashMap;
import java.util.Map;

/** A request's query string ({@code wait=1000&limit=5}). */
final class QueryString {
    private QueryString() {
    }

    /** The parameters of a query string, decoded; the first of a repeated name wins. 400 when one cannot be decoded. */
    static Map<String, String> parse(String raw) {
        Map<String, String> out = new HashMap<>();
        if (raw == null || raw.isEmpty()) {
            return out;
        }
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
            out.putIfAbsent(k, v); // nothing to decode (the common wait=30000): the decoder would return it unchanged
            return;
        }
        try {
            out.putIfAbsent(URLDecoder.decode(k, StandardCharsets.UTF_8), URLDecoder.decode(v, StandardCharsets.UTF_8));
        } catch (IllegalArgumentException e) {
            throw ApiError.badRequest("malformed query parameter '" + part + "': " + e.getMessage());
        }
    }
}
