package io.goalmanager.service;

import org.eclipse.jetty.http.HttpFields;
import org.eclipse.jetty.http.HttpHeader;
import org.eclipse.jetty.server.Response;
import org.eclipse.jetty.util.IteratingCallback;

import java.nio.ByteBuffer;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import java.util.concurrent.atomic.AtomicBoolean;

/**
 * One {@code /events} client: a queue of formatted events bounded in count and bytes, written out by
 * non-blocking writes, one at a time, on the server's threads. Publishers only append to the queue,
 * so a client that does not read costs its queue and one write in flight, never a thread. A full
 * queue ends the stream with an {@code overflow} event; a write the client does not take in time
 * closes the connection.
 */
final class Subscriber extends IteratingCallback {
    /** Bytes written in one go at most (one larger event is written alone). */
    private static final int BATCH_BYTES = 64 * 1024;
    /** How long an {@code overflow} event may wait for a client that does not read before the connection is cut. */
    static final long OVERFLOW_GRACE_MILLIS = 1_000;

    private final EventHub hub;
    private final ServiceContext ctx;
    private final Request request;
    private final Response response;
    private final Set<String> types;
    private final ArrayDeque<byte[]> queue = new ArrayDeque<>(); // guarded by this
    private int queuedBytes; // guarded by this
    /** A last frame (shutdown, overflow) is queued: nothing more is taken. Guarded by this. */
    private boolean closing;
    private boolean lastWritten; // guarded by this
    /** A write is in flight: its completion writes what was queued meanwhile. Guarded by this. */
    private boolean writing;
    private volatile long overflowNanos;
    /** When the write in flight started, 0 when none is. */
    private volatile long writeStartNanos;
    private final AtomicBoolean dispatched = new AtomicBoolean();
    private final AtomicBoolean ended = new AtomicBoolean();
    // touched only by process() and the write's completion, which IteratingCallback runs one at a time
    private int batchFrames;
    private int batchBytes;
    private volatile long frames;
    private volatile long bytes;

    Subscriber(EventHub hub, ServiceContext ctx, Request request, Set<String> types) {
        this.hub = hub;
        this.ctx = ctx;
        this.request = request;
        this.response = request.response();
        this.types = types;
    }

    boolean wants(String type) {
        return types == null || types.contains(type);
    }

    /** True once the stream has ended. */
    boolean isEnded() {
        return ended.get();
    }

    /** Queues a frame before the stream starts (the {@code hello}). */
    synchronized void enqueue(byte[] frame) {
        queue.add(frame);
        queuedBytes += frame.length;
    }

    /** Sets the response headers and lets the queued events flow. */
    void start() {
        response.setStatus(200);
        HttpFields.Mutable h = response.getHeaders();
        h.put(HttpHeader.CONTENT_TYPE, "text/event-stream; charset=utf-8");
        h.put(HttpHeader.CACHE_CONTROL, "no-cache");
        h.put("X-Accel-Buffering", "no");
        wake();
    }

    /** Queues a frame; a full queue ends this subscriber with {@code overflow}. Never blocks. */
    void offer(byte[] frame) {
        boolean full;
        boolean idle;
        synchronized (this) {
            if (closing) {
                return;
            }
            full = queue.size() >= ctx.config().eventQueueCapacity()
                    || (!queue.isEmpty() && queuedBytes + frame.length > ctx.config().eventQueueBytes());
            if (!full) {
                queue.add(frame);
                queuedBytes += frame.length;
            }
            idle = !writing;
        }
        if (full) {
            overflow();
        } else if (idle) {
            wake(); // else the write in flight, when done, takes this frame too: no thread is woken per event
        }
    }

    private void overflow() {
        synchronized (this) {
            if (closing) {
                return; // several publishers found the queue full at once
            }
            closing = true;
            queue.clear();
            queuedBytes = 0;
            queue.add(hub.overflowFrame());
        }
        overflowNanos = System.nanoTime();
        hub.remove(this);
        EventHub.log().warn("event subscriber {} is too slow: more than {} events or {} bytes waiting, disconnected",
                request.remote(), ctx.config().eventQueueCapacity(), ctx.config().eventQueueBytes());
        wake();
    }

    /** Queues a last frame and ends the stream after it. */
    void finish(byte[] last) {
        synchronized (this) {
            if (closing) {
                return;
            }
            closing = true;
            queue.add(last);
            queuedBytes += last.length;
        }
        wake();
    }

    /** Has the queue written out on the server's threads (never on the publisher's). */
    private void wake() {
        if (dispatched.compareAndSet(false, true) && !ctx.dispatch(this::drain)) {
            dispatched.set(false);
            close(new IllegalStateException("the server has stopped"));
        }
    }

    private void drain() {
        dispatched.set(false);
        iterate();
    }

    @Override
    protected Action process() {
        List<byte[]> batch = new ArrayList<>();
        int total = 0;
        boolean last;
        synchronized (this) {
            if (lastWritten) {
                return Action.SUCCEEDED;
            }
            while (!queue.isEmpty() && (total == 0 || total + queue.peek().length <= BATCH_BYTES)) {
                byte[] f = queue.poll();
                total += f.length;
                batch.add(f);
            }
            queuedBytes -= total;
            last = closing && queue.isEmpty();
            if (batch.isEmpty() && !last) {
                writing = false;
                return Action.IDLE;
            }
            writing = true;
            lastWritten = last;
        }
        ByteBuffer buf = ByteBuffer.allocate(total);
        for (byte[] f : batch) {
            buf.put(f);
        }
        buf.flip();
        batchFrames = batch.size();
        batchBytes = total;
        writeStartNanos = System.nanoTime();
        response.write(last, buf, this);
        return Action.SCHEDULED;
    }

    @Override
    protected void onSuccess() {
        writeStartNanos = 0;
        frames += batchFrames;
        bytes += batchBytes;
    }

    @Override
    protected void onCompleteSuccess() {
        end(null);
    }

    @Override
    protected void onCompleteFailure(Throwable cause) {
        end(cause); // the client went away, or did not read in time
    }

    /**
     * Called by the hub's watchdog: a write the client has not taken within the write time, or an
     * {@code overflow} it has not taken within {@link #OVERFLOW_GRACE_MILLIS}, closes the connection.
     */
    void checkStalled(long now) {
        long started = writeStartNanos;
        if (started == 0 || ended.get()) {
            return;
        }
        long over = overflowNanos;
        if (over != 0 && now - Math.max(started, over) > TimeUnit.MILLISECONDS.toNanos(
                Math.min(OVERFLOW_GRACE_MILLIS, ctx.config().writeTimeoutMillis()))) {
            close(new TimeoutException("too slow a subscriber: the overflow event was not read"));
        } else if (now - started > TimeUnit.MILLISECONDS.toNanos(ctx.config().writeTimeoutMillis())) {
            close(new TimeoutException("the client did not read for " + ctx.config().writeTimeoutMillis() + " ms"));
        }
    }

    /** Ends the stream at once by closing the connection (idempotent). */
    void close(Throwable why) {
        request.endPoint().close(why); // a write in flight fails...
        abort(why); // ...and then, or at once when none is, onCompleteFailure ends the stream
    }

    private void end(Throwable failure) {
        if (!ended.compareAndSet(false, true)) {
            return;
        }
        hub.remove(this);
        synchronized (this) {
            closing = true;
            queue.clear();
            queuedBytes = 0;
        }
        if (failure == null) {
            request.completion().succeeded();
        } else {
            request.completion().failed(new org.eclipse.jetty.server.Request.Handler.AbortException(failure));
        }
        request.log(200, bytes, "stream closed after " + frames + " events");
        request.finish();
    }
}
