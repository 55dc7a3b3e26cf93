package io.goalmanager.service;

import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.apache.logging.log4j.ThreadContext;
import org.eclipse.jetty.http.HttpField;
import org.eclipse.jetty.http.HttpFields;
import org.eclipse.jetty.http.HttpHeader;
import org.eclipse.jetty.http.PreEncodedHttpField;
import org.eclipse.jetty.io.EndPoint;
import org.eclipse.jetty.server.Response;
import org.eclipse.jetty.util.Callback;

import java.io.IOException;
import java.lang.invoke.MethodHandles;
import java.lang.invoke.VarHandle;
import java.nio.ByteBuffer;
import java.nio.charset.StandardCharsets;
import java.util.Locale;
import java.util.Map;

/**
 * One HTTP request and its answer, over Jetty's request, response and completion callback: the
 * parsed path and query, the body (read without blocking a thread, within the size limit and the
 * request time), and the answer, written once without blocking. Answering may happen later on
 * another thread (long polls); it is logged to the access log when the answer is out.
 */
final class Request {
    static final String JSON = "application/json; charset=utf-8";
    // the headers of every answer, encoded once: Jetty copies their bytes instead of writing each field
    private static final HttpField JSON_CONTENT_TYPE = new PreEncodedHttpField(HttpHeader.CONTENT_TYPE, JSON);
    private static final HttpField NO_STORE = new PreEncodedHttpField(HttpHeader.CACHE_CONTROL, "no-store");
    private static final HttpField[] CONTENT_LENGTHS = new HttpField[1024];

    private final org.eclipse.jetty.server.Request req;
    private final Response resp;
    private final Callback done;
    private final ServiceContext ctx;
    private final String method;
    private final String path;
    private final QueryString query;
    private final long startNanos = System.nanoTime();
    // once-only flags as fields changed through handles: two objects fewer per request than AtomicBooleans
    private static final VarHandle ANSWERED;
    private static final VarHandle FINISHED;

    static {
        try {
            MethodHandles.Lookup l = MethodHandles.lookup();
            ANSWERED = l.findVarHandle(Request.class, "answered", boolean.class);
            FINISHED = l.findVarHandle(Request.class, "finished", boolean.class);
        } catch (ReflectiveOperationException e) {
            throw new ExceptionInInitializerError(e);
        }
    }

    private volatile boolean answered;
    private volatile boolean finished;
    private final ApiError queryError;
    private volatile long goalId; // 0: none (goal ids start at 1)
    private byte[] body = new byte[0];
    // the headers the handler reads, found in one pass over the fields (each lookup by name would walk them again)
    private String host;
    private String origin;
    private String authorization;
    private String contentType;
    private String preflightMethod;
    private BodyFraming framing;

    Request(org.eclipse.jetty.server.Request req, Response resp, Callback done, ServiceContext ctx) {
        this.req = req;
        this.resp = resp;
        this.done = done;
        this.ctx = ctx;
        String m = req.getMethod();
        // Jetty's parser hands the known methods over as its own constants, in upper case already
        this.method = m.equals("GET") || m.equals("POST") ? m : m.toUpperCase(Locale.ROOT);
        String p = req.getHttpURI().getDecodedPath();
        if (p == null || p.isEmpty()) {
            p = "/";
        }
        while (p.length() > 1 && p.endsWith("/")) {
            p = p.substring(0, p.length() - 1);
        }
        this.path = p;
        QueryString q;
        ApiError bad = null;
        try {
            q = QueryString.parse(req.getHttpURI().getQuery());
        } catch (ApiError e) {
            q = QueryString.parse(null);
            bad = e;
        }
        this.query = q;
        this.queryError = bad;
        readHeaders(req.getHeaders());
        ctx.inFlight().begin();
    }

    /** The first of each header the handler reads (as a lookup by name would give it). */
    private void readHeaders(HttpFields fields) {
        String contentLength = null;
        boolean chunked = false;
        boolean expectsContinue = false;
        for (HttpField f : fields) {
            HttpHeader h = f.getHeader();
            if (h == null) {
                if (preflightMethod == null && f.is("Access-Control-Request-Method")) {
                    preflightMethod = f.getValue();
                }
                continue;
            }
            switch (h) {
                case HOST -> host = host == null ? f.getValue() : host;
                case ORIGIN -> origin = origin == null ? f.getValue() : origin;
                case AUTHORIZATION -> authorization = authorization == null ? f.getValue() : authorization;
                case CONTENT_TYPE -> contentType = contentType == null ? f.getValue() : contentType;
                case CONTENT_LENGTH -> contentLength = contentLength == null ? f.getValue() : contentLength;
                case TRANSFER_ENCODING -> chunked = true;
                case EXPECT -> expectsContinue = true;
                default -> {
                    if (preflightMethod == null && f.is("Access-Control-Request-Method")) {
                        preflightMethod = f.getValue();
                    }
                }
            }
        }
        framing = new BodyFraming(contentLength, chunked, expectsContinue);
    }

    /** The {@code Host} header, or null. */
    String host() {
        return host;
    }

    /** The {@code Origin} header, or null. */
    String origin() {
        return origin;
    }

    /** The {@code Authorization} header, or null. */
    String authorization() {
        return authorization;
    }

    /** The {@code Access-Control-Request-Method} header of a CORS preflight, or null. */
    String preflightMethod() {
        return preflightMethod;
    }

    /** 400 when the query string could not be decoded. */
    void checkQuery() {
        if (queryError != null) {
            throw queryError;
        }
    }

    String method() {
        return method;
    }

    /** The decoded path without a trailing slash ({@code /goals/7}). */
    String path() {
        return path;
    }

    /** Sets a header of the answer (before it is sent). */
    void responseHeader(String name, String value) {
        resp.getHeaders().put(name, value);
    }

    /**
     * Adds a header Jetty knows that nothing before it sets ({@code Location}, once per submitted goal):
     * its name is not looked up again, nor the answer's fields searched for it as a put would.
     */
    void addResponseHeader(HttpHeader name, String value) {
        resp.getHeaders().add(name, value);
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

    /**
     * Names the goal of this request: its access log line is tagged with it. The thread is not tagged
     * here (log4j's ThreadContext copies its map on each change, twice a request): an endpoint that
     * logs, or has the goal layer log, on this thread calls {@link #tagThread()}.
     */
    void goal(long id) {
        this.goalId = id;
    }

    /** Tags every line logged on this thread from now on with the request's goal (removed by ApiHandler when the endpoint returns). */
    void tagThread() {
        long id = goalId;
        if (id != 0) {
            ThreadContext.put("goal", Long.toString(id));
        }
    }

    /** What the headers say of the body. */
    BodyFraming framing() {
        return framing;
    }

    /** The media type of the body, lower case without parameters ({@code application/json}), or null. */
    String mediaType() {
        String ct = contentType;
        if (ct == null) {
            return null;
        }
        int semi = ct.indexOf(';');
        return (semi < 0 ? ct : ct.substring(0, semi)).trim().toLowerCase(Locale.ROOT);
    }

    // ------------------------------------------------------------------ the body

    /**
     * Reads the whole body without holding a thread while it arrives, then runs {@code then} (on the
     * thread that read its last part). At most {@link ServiceConfig#maxBodyBytes()} bytes: a declared
     * larger {@code Content-Length} is refused before a byte is read, a chunked body once it passes the
     * limit (413). A body that does not arrive within the request time gets 408 and the connection is
     * closed.
     */
    void readBody(Runnable then) {
        int max = ctx.config().maxBodyBytes();
        if (framing.malformed()) {
            throw ApiError.badRequest("malformed Content-Length " + framing.contentLength());
        }
        long declared = framing.declared();
        if (declared > max) {
            throw tooLarge(max); // known too large: not a byte of it is read
        }
        new BodyReader(this, req, ctx, max, declared, body -> {
            this.body = body;
            then.run();
        }).start();
    }

    /**
     * Answers an error found before the body was read. A declared body within the size limit is read
     * first, and dropped: answered at once, Jetty would close the connection on the body still unread,
     * and a client still sending it would get a reset, which can lose the answer it was sent. A body
     * of unknown or too large a size, or an error that closes the connection anyway, is not waited for,
     * nor a body the client sends only when asked ({@code Expect: 100-continue}): it is not asked.
     */
    void refuse(ApiError e) {
        long declared = framing.declared();
        int max = ctx.config().maxBodyBytes();
        if (declared <= 0 || declared > max || framing.expectsContinue() || "close".equalsIgnoreCase(e.headers().get("Connection"))) {
            error(e);
            return;
        }
        new BodyReader(this, req, ctx, max, declared, body -> error(e)).start();
    }

    static ApiError tooLarge(int max) {
        return new ApiError(413, "request body larger than " + max + " bytes", Map.of("Connection", "close"));
    }

    /** The body as read by {@link #readBody} (empty when the request has none). */
    byte[] body() throws IOException {
        return body;
    }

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

    // ------------------------------------------------------------------ the answer

    boolean answered() {
        return answered;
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

    /** Answers with JSON already written ({@link JsonViews#goalBytes}). */
    void jsonBytes(int status, byte[] json) {
        send(status, JSON, json, Map.of());
    }

    /** Answers with {@code {"error": message}}. */
    void error(ApiError e) {
        send(e.status(), JSON, errorBody(ctx.json(), e.getMessage()), e.headers());
    }

    static byte[] errorBody(com.fasterxml.jackson.databind.ObjectMapper json, String message) {
        try {
            return json.writeValueAsBytes(json.createObjectNode().put("error", message));
        } catch (JsonProcessingException x) {
            return "{\"error\":\"internal error\"}".getBytes(StandardCharsets.UTF_8);
        }
    }

    /**
     * Answers once, without blocking: the write goes out when the client takes it. A client that does
     * not take it within the write time has its connection closed; one that went away is not an error.
     */
    void send(int status, String contentType, byte[] bytes, Map<String, String> headers) {
        if (!ANSWERED.compareAndSet(this, false, true)) {
            return;
        }
        resp.setStatus(status);
        HttpFields.Mutable h = resp.getHeaders();
        // added, not put: nothing before the answer sets these (a put searches the fields for its name)
        if (JSON.equals(contentType)) {
            h.add(JSON_CONTENT_TYPE);
        } else if (contentType != null) {
            h.add(HttpHeader.CONTENT_TYPE, contentType);
        }
        h.add(NO_STORE);
        if (!headers.isEmpty()) {
            headers.forEach(h::put);
        }
        boolean empty = bytes.length == 0 || status == 204 || status == 304;
        if (!empty) {
            h.add(contentLength(bytes.length));
        }
        AnswerWritten w = new AnswerWritten(this, ctx, status, empty ? 0 : bytes.length);
        resp.write(true, empty ? ByteBuffer.allocate(0) : ByteBuffer.wrap(bytes), w);
        w.watch();
    }

    /**
     * The {@code Content-Length} field of an answer of {@code n} bytes. Jetty reads the field's number
     * (it writes the header's digits itself), but a field made from a number makes its text too; the
     * fields of the lengths answers usually have are made once and kept (immutable, so a race only
     * makes one twice).
     */
    static HttpField contentLength(int n) {
        if (n >= CONTENT_LENGTHS.length) {
            return new HttpField.LongValueHttpField(HttpHeader.CONTENT_LENGTH, n);
        }
        HttpField f = CONTENT_LENGTHS[n];
        if (f == null) {
            f = new HttpField.LongValueHttpField(HttpHeader.CONTENT_LENGTH, n);
            CONTENT_LENGTHS[n] = f;
        }
        return f;
    }

    /** The connection's end point (to close it when a client stalls). */
    EndPoint endPoint() {
        return req.getConnectionMetaData().getConnection().getEndPoint();
    }

    /** Drops the connection without an answer (reading the request failed: the client is gone or too slow). */
    void abort(int loggedStatus, String why) {
        answered = true;
        endPoint().close();
        done.failed(new org.eclipse.jetty.server.Request.Handler.AbortException(why));
        log(loggedStatus, -1, why);
        finish();
    }

    /** The request is over (answered, aborted, or its stream closed); counted once. */
    void finish() {
        if (FINISHED.compareAndSet(this, false, true)) {
            ctx.inFlight().end();
        }
    }

    /**
     * The request stays open without a thread (a long poll or an event stream): Jetty's idle timeout
     * must not end it, the service's own timers do.
     */
    void keepOpen() {
        req.addIdleTimeoutListener(t -> false);
    }

    /** Marks the request answered by a stream (the event stream writes its own response). */
    boolean startStream() {
        return ANSWERED.compareAndSet(this, false, true);
    }

    /** Jetty's response, for the event stream. */
    Response response() {
        return resp;
    }

    /** Jetty's completion callback, for the event stream. */
    Callback completion() {
        return done;
    }

    /** The client's address. */
    String remote() {
        return org.eclipse.jetty.server.Request.getRemoteAddr(req);
    }

    /** Writes the access log line: who, what, the status, bytes sent (-1: the client was gone), time taken. */
    void log(int status, long bytes, String note) {
        if (!ctx.config().accessLog() || !ctx.accessLog().isInfoEnabled()) {
            return;
        }
        String raw = req.getHttpURI().getPath();
        String q = req.getHttpURI().getQuery();
        long ms = (System.nanoTime() - startNanos) / 1_000_000;
        String before = ThreadContext.get("goal");
        String goal = goalId == 0 ? null : Long.toString(goalId);
        if (goal != null) {
            ThreadContext.put("goal", goal);
        }
        try {
            ctx.accessLog().info("{} \"{} {}{}\" {} {} {}ms{}", remote(), method, raw, q == null ? "" : "?" + q, status,
                    bytes < 0 ? "-" : bytes, ms, note == null ? "" : " " + note);
        } finally {
            if (goal != null) {
                if (before == null) {
                    ThreadContext.remove("goal");
                } else {
                    ThreadContext.put("goal", before);
                }
            }
        }
    }
}
