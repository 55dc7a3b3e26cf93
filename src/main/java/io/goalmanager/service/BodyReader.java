package io.goalmanager.service;

import org.eclipse.jetty.io.Content;
import org.eclipse.jetty.util.thread.Scheduler;

import java.io.ByteArrayOutputStream;
import java.nio.ByteBuffer;
import java.util.Arrays;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.function.Consumer;

/** Reads chunks as they come; demands more when none is there, so no thread waits for the client. */
final class BodyReader {
    private final Request request;
    private final org.eclipse.jetty.server.Request req;
    private final ServiceContext ctx;
    private final int max;
    private final Consumer<byte[]> then;
    private final ByteArrayOutputStream buf;
    // a declared Content-Length gets its array at once, filled straight from Jetty's chunks (one copy)
    private final byte[] exact;
    private int filled;
    private final AtomicBoolean reading = new AtomicBoolean(true);
    private volatile Scheduler.Task deadline;

    /** {@code then} gets the whole body, on the thread that read its last part. */
    BodyReader(Request request, org.eclipse.jetty.server.Request req, ServiceContext ctx, int max, long declared,
               Consumer<byte[]> then) {
        this.request = request;
        this.req = req;
        this.ctx = ctx;
        this.max = max;
        this.then = then;
        this.exact = declared < 0 ? null : new byte[(int) declared];
        this.buf = declared < 0 ? new ByteArrayOutputStream(256) : null;
    }

    void start() {
        read();
    }

    /** The body is not all there: from now it has the request time (a body that came with the headers needs no timer). */
    private void armDeadline() {
        if (deadline == null) {
            deadline = ctx.scheduler().schedule(this::expire, ctx.config().requestTimeoutMillis(), TimeUnit.MILLISECONDS);
        }
    }

    private void expire() {
        if (reading.compareAndSet(true, false)) {
            request.error(new ApiError(408, "client too slow: request body not received within "
                    + ctx.config().requestTimeoutMillis() + " ms", Map.of("Connection", "close")));
        }
    }

    private boolean stop() {
        if (!reading.compareAndSet(true, false)) {
            return false;
        }
        Scheduler.Task t = deadline;
        if (t != null) {
            t.cancel();
        }
        return true;
    }

    private void read() {
        while (reading.get()) {
            Content.Chunk chunk = req.read();
            if (chunk == null) {
                armDeadline(); // demand callbacks run one at a time: no race on the field
                req.demand(this::read);
                return;
            }
            if (Content.Chunk.isFailure(chunk)) {
                Throwable x = chunk.getFailure();
                if (stop()) {
                    if (x instanceof TimeoutException) {
                        request.error(new ApiError(408, "client too slow: the request body stalled",
                                Map.of("Connection", "close")));
                    } else {
                        request.abort(400, "reading the request failed: " + x);
                    }
                }
                return;
            }
            ByteBuffer b = chunk.getByteBuffer();
            int n = b.remaining();
            int size = exact != null ? filled : buf.size();
            // Jetty delivers no more than the declared length; the check covers a chunked body
            boolean over = size + n > (exact != null ? exact.length : max);
            if (!over && n > 0) {
                if (exact != null) {
                    b.get(exact, filled, n);
                    filled += n;
                } else {
                    byte[] part = new byte[n];
                    b.get(part);
                    buf.write(part, 0, n);
                }
            }
            boolean last = chunk.isLast();
            chunk.release();
            if (over) {
                if (stop()) {
                    request.error(Request.tooLarge(max)); // the rest is never stored; Jetty drops it or closes the connection
                }
                return;
            }
            if (last) {
                if (stop()) {
                    then.accept(exact == null ? buf.toByteArray() : filled == exact.length ? exact : Arrays.copyOf(exact, filled));
                }
                return;
            }
        }
    }
}
