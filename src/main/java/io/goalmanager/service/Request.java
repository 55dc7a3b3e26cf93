package io.goalmanager.service;

import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import com.sun.net.httpserver.Headers;
import com.sun.net.httpserver.HttpExchange;
import org.apache.logging.log4j.ThreadContext;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.URLDecoder;
import java.nio.charset.StandardCharsets;
import java.util.HashMap;
import java.util.Map;
import java.util.concurrent.atomic.AtomicBoolean;

/**
 * One HTTP request and its answer: the parsed path and query, the body read within the size limit,
 * and the response written under the write deadline. A request is answered once; answering may
 * happen later on another thread (long polls), and is logged to the access log then.
 */
final class Request {
    static final String JSON = "application/json; charset=utf-8";

    private final HttpExchange ex;
    private final ServiceContext ctx;
    private final String method;
    private final String path;
    private final Map<String, String> query;
    private final long startNanos = System.nanoTime();
    private final AtomicBoolean answered = new AtomicBoolean();
    private final AtomicBoolean finished = new AtomicBoolean();
    private final ApiError queryError;
    private volatile String goalId;

    Request(HttpExchange ex, ServiceContext ctx) {
        this.ex = ex;
        this.ctx = ctx;
        this.method = ex.getRequestMethod().toUpperCase(java.util.Locale.ROOT);
        String p = ex.getRequestURI().getPath();
        if (p == null || p.isEmpty()) {
            p = "/";
        }
        while (p.length() > 1 && p.endsWith("/")) {
            p = p.substring(0, p.length() - 1);
        }
        this.path = p;
        Map<String, String> q;
        ApiError bad = null;
        try {
            q = parseQuery(ex.getRequestURI().getRawQuery());
        } catch (ApiError e) {
            q = Map.of();
            bad = e;
        }
        this.query = q;
        this.queryError = bad;
        ctx.inFlight().begin();
    }

    /** 400 when the query string could not be decoded. */
    void checkQuery() {
        if (queryError != null) {
            throw queryError;
        }
    }

    private static Map<String, String> parseQuery(String raw) {
        Map<String, String> out = new HashMap<>();
        if (raw == null || raw.isEmpty()) {
            return out;
        }
        for (String part : raw.split("&")) {
            if (part.isEmpty()) {
                continue;
            }
            int eq = part.indexOf('=');
            String k = eq < 0 ? part : part.substring(0, eq);
            String v = eq < 0 ? "" : part.substring(eq + 1);
            try {
                out.putIfAbsent(URLDecoder.decode(k, StandardCharsets.UTF_8), URLDecoder.decode(v, StandardCharsets.UTF_8));
            } catch (IllegalArgumentException e) {
                throw ApiError.badRequest("malformed query parameter '" + part + "': " + e.getMessage());
            }
        }
        return out;
    }

    HttpExchange exchange() {
        return ex;
    }

    String method() {
        return method;
    }

    /** The decoded path without a trailing slash ({@code /goals/7}). */
    String path() {
        return path;
    }

    /** A query parameter, or null. */
    String param(String name) {
        return query.get(name);
    }

    /** A non-negative whole-number query parameter ({@code wait} in ms, {@code limit}), {@code dflt} when absent; 400 when malformed. */
    long longParam(String name, long dflt) {
        String v = query.get(name);
        if (v == null) {
            return dflt;
        }
        try {
            long n = Long.parseLong(v.trim());
            if (n < 0) {
                throw ApiError.badRequest("query parameter " + name + " must not be negative, got " + v);
            }
            return n;
        } catch (NumberFormatException e) {
            throw ApiError.badRequest("query parameter " + name + " must be a whole number, got '" + v + "'");
        }
    }

    /** Tags the access log line, and any line logged while handling this request, with its goal. */
    void goal(long id) {
        this.goalId = String.valueOf(id);
        ThreadContext.put("goal", goalId); // removed by ApiHandler when the handler returns
    }

    /** True when the request carries a body (a Content-Length above 0, or chunked). */
    boolean hasBody() {
        Headers h = ex.getRequestHeaders();
        String te = h.getFirst("Transfer-Encoding");
        if (te != null) {
            return true;
        }
        String cl = h.getFirst("Content-Length");
        return cl != null && !cl.trim().equals("0");
    }

    /**
     * The body: at most {@link ServiceConfig#maxBodyBytes()} bytes (413 beyond; only one byte more is
     * ever read, so an oversized body is never buffered). Ends the request deadline.
     */
    byte[] body() throws IOException {
        int max = ctx.config().maxBodyBytes();
        String cl = ex.getRequestHeaders().getFirst("Content-Length");
        long declared = -1;
        if (cl != null) {
            try {
                declared = Long.parseLong(cl.trim());
            } catch (NumberFormatException e) {
                throw ApiError.badRequest("malformed Content-Length " + cl);
            }
            if (declared > max) {
                throw tooLarge(max); // known too large: not a byte of it is read
            }
        }
        ByteArrayOutputStream buf = new ByteArrayOutputStream(declared < 0 ? 256 : (int) declared);
        byte[] chunk = new byte[8192];
        InputStream in = ex.getRequestBody();
        int total = 0;
        while (true) {
            int want = Math.min(chunk.length, max + 1 - total);
            int n = in.read(chunk, 0, want);
            if (n < 0) {
                break;
            }
            total += n;
            if (total > max) {
                throw tooLarge(max);
            }
            buf.write(chunk, 0, n);
        }
        ctx.pool().clearDeadline();
        return buf.toByteArray();
    }

    private static ApiError tooLarge(int max) {
        return new ApiError(413, "request body larger than " + max + " bytes", Map.of("Connection", "close"));
    }

    /** Bytes of an oversized body read and thrown away after the 413, so that the client can read the answer. */
    static final long DISCARD_LIMIT = 16L << 20;
    /** Time allowed for that. */
    static final long DISCARD_MILLIS = 2_000;

    /** The body as UTF-8 text. */
    String text() throws IOException {
        return new String(body(), StandardCharsets.UTF_8);
    }

    /** The body as a JSON object; 400 with the line and column when it is not one. */
    ObjectNode jsonObject() throws IOException {
        byte[] b = body();
        JsonNode n;
        try {
            n = b.length == 0 ? null : ctx.json().readTree(b);
        } catch (JsonProcessingException e) {
            JsonLocation at = e.getLocation();
            String where = at == null ? "" : " at line " + at.getLineNr() + ", column " + at.getColumnNr();
            throw ApiError.badRequest("malformed JSON" + where + ": " + e.getOriginalMessage());
        }
        if (n == null || n.isMissingNode()) {
            throw ApiError.badRequest("the body must be a JSON object, but it is empty");
        }
        if (!n.isObject()) {
            throw ApiError.badRequest("the body must be a JSON object, got " + kind(n));
        }
        return (ObjectNode) n;
    }

    /** The JSON type name of a node, for messages. */
    static String kind(JsonNode n) {
        if (n == null || n.isNull()) {
            return "null";
        }
        if (n.isTextual()) {
            return "a string";
        }
        if (n.isNumber()) {
            return "a number";
        }
        if (n.isBoolean()) {
            return "a boolean";
        }
        if (n.isArray()) {
            return "an array";
        }
        return "an object";
    }

    boolean answered() {
        return answered.get();
    }

    /** Answers with a JSON value. */
    void json(int status, Object value) {
        byte[] b;
        try {
            b = ctx.json().writeValueAsBytes(value);
        } catch (JsonProcessingException e) {
            throw new IllegalStateException("cannot write JSON", e);
        }
        send(status, JSON, b, Map.of());
    }

    /** Answers with {@code {"error": message}}. */
    void error(ApiError e) {
        ObjectNode n = ctx.json().createObjectNode().put("error", e.getMessage());
        byte[] b;
        try {
            b = ctx.json().writeValueAsBytes(n);
        } catch (JsonProcessingException x) {
            b = "{\"error\":\"internal error\"}".getBytes(StandardCharsets.UTF_8);
        }
        send(e.status(), JSON, b, e.headers());
    }

    /** Answers once; a client that went away meanwhile is not an error. */
    void send(int status, String contentType, byte[] body, Map<String, String> headers) {
        if (!answered.compareAndSet(false, true)) {
            return;
        }
        Headers h = ex.getResponseHeaders();
        if (contentType != null) {
            h.set("Content-Type", contentType);
        }
        h.set("Cache-Control", "no-store");
        headers.forEach(h::set);
        ctx.pool().deadline(ctx.config().writeTimeoutMillis());
        boolean ok = false;
        try {
            // HEAD: the status and headers only (the JDK server refuses a body length for HEAD)
            boolean empty = body.length == 0 || status == 204 || status == 304 || method.equals("HEAD");
            ex.sendResponseHeaders(status, empty ? -1 : body.length);
            if (!empty) {
                try (OutputStream out = ex.getResponseBody()) {
                    out.write(body);
                    if (status == 413) {
                        out.flush();
                        discardRest();
                    }
                }
            }
            ok = true;
        } catch (IOException e) {
            // the client closed the connection, or did not read in time: nothing left to tell it
        } finally {
            ex.close();
            ctx.pool().clearDeadline();
            log(status, ok ? body.length : -1, null);
            finish();
        }
    }

    /** Drops the connection without an answer (reading the request failed: the client is gone or too slow). */
    void abort(int loggedStatus, String why) {
        answered.set(true);
        ex.close();
        log(loggedStatus, -1, why);
        finish();
    }

    /** The request is over (answered, aborted, or its stream closed); counted once. */
    void finish() {
        if (finished.compareAndSet(false, true)) {
            ctx.inFlight().end();
        }
    }

    /**
     * Reads and drops what is left of an oversized body (bounded, never stored). Closing a socket with
     * unread input makes TCP reset the connection, and the client would lose the 413 it was sent: the
     * "lingering close" of other HTTP servers.
     */
    private void discardRest() {
        ctx.pool().deadline(DISCARD_MILLIS);
        byte[] scratch = new byte[8192];
        long total = 0;
        try {
            InputStream in = ex.getRequestBody();
            int n;
            while (total < DISCARD_LIMIT && (n = in.read(scratch)) >= 0) {
                total += n;
            }
        } catch (IOException e) {
            // the client gave up or stalled: the connection closes either way
        } finally {
            ctx.pool().deadline(ctx.config().writeTimeoutMillis());
        }
    }

    /** Marks the request answered by a stream (the event stream writes its own response). */
    boolean startStream() {
        return answered.compareAndSet(false, true);
    }

    /** Writes the access log line: who, what, the status, bytes sent (-1: the client was gone), time taken. */
    void log(int status, long bytes, String note) {
        if (!ctx.config().accessLog() || !ctx.accessLog().isInfoEnabled()) {
            return;
        }
        String raw = ex.getRequestURI().getRawPath();
        String q = ex.getRequestURI().getRawQuery();
        long ms = (System.nanoTime() - startNanos) / 1_000_000;
        String before = ThreadContext.get("goal");
        if (goalId != null) {
            ThreadContext.put("goal", goalId);
        }
        try {
            ctx.accessLog().info("{} \"{} {}{}\" {} {} {}ms{}", ex.getRemoteAddress().getAddress().getHostAddress(),
                    method, raw, q == null ? "" : "?" + q, status, bytes < 0 ? "-" : bytes, ms,
                    note == null ? "" : " " + note);
        } finally {
            if (goalId != null) {
                if (before == null) {
                    ThreadContext.remove("goal");
                } else {
                    ThreadContext.put("goal", before);
                }
            }
        }
    }
}
