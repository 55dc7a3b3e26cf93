package io.goalmanager.service;

import org.eclipse.jetty.io.ManagedSelector;
import org.eclipse.jetty.io.SocketChannelEndPoint;
import org.eclipse.jetty.server.ConnectionFactory;
import org.eclipse.jetty.server.Server;
import org.eclipse.jetty.server.ServerConnector;
import org.eclipse.jetty.server.internal.HttpConnection;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.channels.SelectionKey;
import java.nio.channels.SocketChannel;
import java.util.concurrent.atomic.LongAdder;

/**
 * The service's connector: one acceptor, one selector, and connections that read their socket only
 * when there can be something to read. Jetty reads a connection again as soon as it has answered a
 * request, and once more when that finds nothing; a client that waits for its answer has sent nothing
 * yet, so both reads are system calls that find nothing (about 1.5 us each here, two per goal
 * submitted and polled). After a read that took all the socket held, this connection's reads for its
 * next request find nothing without a system call until the selector reports the socket readable
 * again; Jetty then waits for the selector as after any empty read. Reads inside a request (its body)
 * always go to the socket. The selector watches the socket level-triggered, so whatever arrived in
 * between (a pipelined request, the end of the stream) is reported at its next pass: nothing is lost,
 * at most one pass is waited. A connection resumed after an answer another thread wrote reads at once
 * ({@link ServerThreads}): its client may have sent the next request by then. Whether a read is for
 * the next request is read from the parser of Jetty's HTTP/1.1 connection class, internal as for
 * {@link HeaderDeadlines}.
 */
final class ServiceConnector extends ServerConnector {
    private final LongAdder skipped = new LongAdder();

    ServiceConnector(Server server, ConnectionFactory factory) {
        super(server, 1, 1, factory);
    }

    /** Reads answered without a system call so far (for tests). */
    long readsSkipped() {
        return skipped.sum();
    }

    @Override
    protected SocketChannelEndPoint newEndPoint(SocketChannel channel, ManagedSelector selector, SelectionKey key) {
        SocketChannelEndPoint endPoint = new ReadWhenReady(channel, selector, key, this);
        endPoint.setIdleTimeout(getIdleTimeout());
        return endPoint;
    }

    /** A socket end point that does not read again what its last read emptied, until the selector says so. */
    static final class ReadWhenReady extends SocketChannelEndPoint {
        // true from a read that emptied the socket until the selector reports it ready; one thread
        // fills at a time (Jetty's fill interest), and selection happens-before the fill it leads to
        private volatile boolean emptied;
        private final LongAdder skipped;

        ReadWhenReady(SocketChannel channel, ManagedSelector selector, SelectionKey key, ServiceConnector connector) {
            super(channel, selector, key, connector.getScheduler());
            this.skipped = connector.skipped;
        }

        @Override
        public Runnable onSelected() {
            emptied = false;
            return super.onSelected();
        }

        /** The next fill reads the socket: there may be something to read although the selector has not said so. */
        void readAtOnce() {
            emptied = false;
        }

        @Override
        public int fill(ByteBuffer buffer) throws IOException {
            if (emptied && betweenRequests()) {
                skipped.increment();
                return 0;
            }
            // Jetty's buffers are filled after their content, up to their capacity
            int room = buffer.capacity() - buffer.limit();
            int n = super.fill(buffer);
            emptied = room > 0 && n >= 0 && n < room; // less than there was room for: the socket held no more
            return n;
        }

        /**
         * Only a read for the next request may be skipped. A read inside a request (its body, or what
         * Jetty takes of an unread body once the answer is out) goes to the socket: a body that came
         * after its headers would be taken for a body not sent, and Jetty would close the connection
         * with those bytes unread, which resets it and can lose the answer already written.
         */
        private boolean betweenRequests() {
            return getConnection() instanceof HttpConnection h && h.getParser().isStart();
        }
    }
}
