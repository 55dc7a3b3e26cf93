package io.goalmanager.service;

import com.sun.net.httpserver.Headers;
import com.sun.net.httpserver.HttpExchange;

import java.io.IOException;
import java.io.OutputStream;
import java.util.Set;
import java.util.concurrent.ArrayBlockingQueue;
import java.util.concurrent.atomic.AtomicBoolean;

/**
 * One {@code /events} client: a bounded queue of formatted events, written out by at most one worker
 * task at a time. {@code scheduled} is true while a task owns the writing (and, at first, until the
 * response headers are out), so writes never interleave.
 */
final class Subscriber {
    /** Frames written in one go before the worker is handed back to other requests. */
    private static final int BATCH = 512;

    private final EventHub hub;
    private final ServiceContext ctx;
    private final Request request;
    private final Set<String> types;
    private final ArrayBlockingQueue<byte[]> queue;
    private final AtomicBoolean scheduled = new AtomicBoolean(true);
    private final AtomicBoolean overflowed = new AtomicBoolean();
    private volatile boolean closing;
    private volatile boolean closed;
    private OutputStream out;
    /** The drain task while it writes, so that an overflow can cut a write blocked on this client. */
    private volatile WorkerPool.IoHandle writer;
    private long events;
    private long bytes;

    Subscriber(EventHub hub, ServiceContext ctx, Request request, Set<String> types) {
        this.hub = hub;
        this.ctx = ctx;
        this.request = request;
        this.types = types;
        this.queue = new ArrayBlockingQueue<>(ctx.config().eventQueueCapacity() + 1);
    }

    boolean wants(String type) {
        return types == null || types.contains(type);
    }

    /** Queues a frame before the stream starts. */
    void enqueue(byte[] frame) {
        queue.offer(frame);
    }

    /** Sends the response headers, then lets queued events flow. */
    void start() {
        HttpExchange ex = request.exchange();
        Headers h = ex.getResponseHeaders();
        h.set("Content-Type", "text/event-stream; charset=utf-8");
        h.set("Cache-Control", "no-cache");
        h.set("X-Accel-Buffering", "no");
        ctx.pool().deadline(ctx.config().writeTimeoutMillis());
        try {
            ex.sendResponseHeaders(200, 0);
            out = ex.getResponseBody();
        } catch (IOException e) {
            close();
            return;
        } finally {
            ctx.pool().clearDeadline();
        }
        scheduled.set(false);
        schedule();
    }

    /** Queues a frame; a full queue disconnects this subscriber. Never blocks. */
    void offer(byte[] frame) {
        if (closing || closed) {
            return;
        }
        if (!queue.offer(frame)) {
            overflow();
            return;
        }
        schedule();
    }

    private void overflow() {
        if (!overflowed.compareAndSet(false, true)) {
            return; // several publishers found the queue full at once
        }
        closing = true;
        hub.remove(this);
        queue.clear();
        queue.offer(hub.overflowFrame(ctx.config().eventQueueCapacity()));
        EventHub.log().warn("event subscriber {} is too slow: more than {} events waiting, disconnected",
                request.exchange().getRemoteAddress(), ctx.config().eventQueueCapacity());
        WorkerPool.IoHandle w = writer;
        if (w != null) {
            w.interruptIo(); // a write blocked on this client would hold a worker until the write timeout
        }
        schedule();
    }

    /** Queues a last frame and ends the stream after it. */
    void finish(byte[] last) {
        if (closed) {
            return;
        }
        closing = true;
        if (!queue.offer(last)) {
            queue.clear();
            queue.offer(last);
        }
        schedule();
    }

    private void schedule() {
        if ((queue.isEmpty() && !closing) || !scheduled.compareAndSet(false, true)) {
            return;
        }
        if (!ctx.pool().dispatch(this::drain)) {
            close();
        }
    }

    private void drain() {
        writer = ctx.pool().currentIo();
        try {
            int n = 0;
            byte[] f;
            while (n < BATCH && (f = queue.poll()) != null) {
                ctx.pool().deadline(ctx.config().writeTimeoutMillis());
                out.write(f);
                events++;
                bytes += f.length;
                n++;
            }
            ctx.pool().deadline(ctx.config().writeTimeoutMillis());
            out.flush();
            ctx.pool().clearDeadline();
            if (closing && queue.isEmpty()) {
                close();
                return;
            }
        } catch (IOException e) {
            writer = null;
            close(); // the client went away, or did not read within the write timeout
            return;
        }
        writer = null;
        scheduled.set(false);
        schedule(); // events that came meanwhile (or the rest of a long batch), as a new task
    }

    /** Ends the stream (idempotent). */
    void close() {
        synchronized (this) {
            if (closed) {
                return;
            }
            closed = true;
        }
        hub.remove(this);
        queue.clear();
        ctx.pool().deadline(ctx.config().writeTimeoutMillis());
        try {
            if (out != null) {
                out.close(); // the last chunk: the client sees the stream end
            }
        } catch (IOException e) {
            // already broken: nothing to end
        } finally {
            request.exchange().close();
            ctx.pool().clearDeadline();
        }
        request.log(200, bytes, "stream closed after " + events + " events");
        request.finish();
    }
}
