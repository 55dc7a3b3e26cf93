package io.goalmanager.service;

import org.eclipse.jetty.http.HttpParser;
import org.eclipse.jetty.io.Connection;
import org.eclipse.jetty.server.internal.HttpConnection;

import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;

/**
 * The time a client has for its request line and headers. Jetty parses them without a thread, so a
 * client sending them a byte at a time (slowloris) costs only its connection; but each byte resets
 * the idle timeout, so it could keep that connection for ever. A sweep over the open connections
 * closes those whose request has been in its headers longer than
 * {@link ServiceConfig#requestTimeoutMillis()} (seen at one sweep, still there a timeout later).
 * Jetty has no such deadline of its own; the parser's state is read from its HTTP/1.1 connection
 * class ({@code org.eclipse.jetty.server.internal.HttpConnection}, public but internal: a Jetty
 * upgrade may move it, and the service tests of slow headers then fail).
 */
final class HeaderDeadlines implements Connection.Listener {
    private final ServiceContext ctx;
    private final long timeoutNanos;
    private final long everyMillis;
    private final Map<HttpConnection, Watch> open = new ConcurrentHashMap<>();
    private volatile boolean stopped;

    /** When the current request of a connection was first seen in its headers (0: it is not). */
    private static final class Watch {
        long since;
        long messages;
    }

    HeaderDeadlines(ServiceContext ctx) {
        this.ctx = ctx;
        long timeout = ctx.config().requestTimeoutMillis();
        this.timeoutNanos = TimeUnit.MILLISECONDS.toNanos(timeout);
        this.everyMillis = Math.max(10, Math.min(250, timeout / 4));
    }

    @Override
    public void onOpened(Connection connection) {
        if (connection instanceof HttpConnection h) {
            open.put(h, new Watch());
        }
    }

    @Override
    public void onClosed(Connection connection) {
        open.remove(connection);
    }

    /** Starts sweeping (the scheduler runs once the server has started). */
    void start() {
        ctx.scheduler().schedule(this::sweep, everyMillis, TimeUnit.MILLISECONDS);
    }

    void stop() {
        stopped = true;
    }

    /** Open connections (for tests and the limits). */
    int connections() {
        return open.size();
    }

    private void sweep() {
        if (stopped) {
            return;
        }
        long now = System.nanoTime();
        for (Map.Entry<HttpConnection, Watch> e : open.entrySet()) {
            HttpConnection c = e.getKey();
            Watch w = e.getValue();
            HttpParser.State state = c.getParser().getState();
            boolean inHeaders = state != HttpParser.State.START && state.ordinal() < HttpParser.State.CONTENT.ordinal();
            if (!inHeaders) {
                w.since = 0;
                continue;
            }
            long messages = c.getMessagesIn();
            if (w.since == 0 || w.messages != messages) {
                w.since = now;
                w.messages = messages;
            } else if (now - w.since > timeoutNanos) {
                open.remove(c);
                String why = "client too slow: request headers not received within " + ctx.config().requestTimeoutMillis() + " ms";
                if (ctx.config().accessLog() && ctx.accessLog().isInfoEnabled()) {
                    ctx.accessLog().info("{} \"-\" 408 - {}ms {}", c.getEndPoint().getRemoteSocketAddress(),
                            (now - w.since) / 1_000_000, why);
                }
                c.getEndPoint().close(new TimeoutException(why));
            }
        }
        try {
            ctx.scheduler().schedule(this::sweep, everyMillis, TimeUnit.MILLISECONDS);
        } catch (RuntimeException e) {
            // the scheduler has stopped with the server
        }
    }
}
