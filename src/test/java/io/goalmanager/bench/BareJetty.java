package io.goalmanager.bench;

import org.eclipse.jetty.http.HttpHeader;
import org.eclipse.jetty.server.Handler;
import org.eclipse.jetty.server.HttpConfiguration;
import org.eclipse.jetty.server.HttpConnectionFactory;
import org.eclipse.jetty.server.Request;
import org.eclipse.jetty.server.Response;
import org.eclipse.jetty.server.Server;
import org.eclipse.jetty.server.ServerConnector;
import org.eclipse.jetty.util.Callback;
import org.eclipse.jetty.util.thread.QueuedThreadPool;

import java.nio.ByteBuffer;
import java.nio.charset.StandardCharsets;

/**
 * The baseline of {@link ServiceBench}: Jetty configured as the service is (same thread pool, one
 * acceptor, one selector; Jetty's own connections, not the service's, which skip reads that would
 * find nothing), with a handler that does nothing but answer a fixed ended goal object (201 to a
 * POST, 200 otherwise). Driven by the same clients, it is the ceiling of any service on stock Jetty
 * on this machine at this moment.
 */
final class BareJetty implements AutoCloseable {
    /** The answer: a goal that has ended, so that a client's flow ends after one exchange per request. */
    private static final byte[] BODY = "{\"id\":1,\"status\":\"SUCCEEDED\"}".getBytes(StandardCharsets.UTF_8);

    private final Server server;
    private final ServerConnector connector;

    BareJetty() throws Exception {
        QueuedThreadPool pool = new QueuedThreadPool(16 + 3, 4);
        pool.setName("bench-bare-jetty");
        pool.setDaemon(true);
        pool.setReservedThreads(1);
        server = new Server(pool);
        HttpConfiguration http = new HttpConfiguration();
        http.setSendServerVersion(false);
        connector = new ServerConnector(server, 1, 1, new HttpConnectionFactory(http));
        connector.setHost("127.0.0.1");
        server.addConnector(connector);
        server.setHandler(new Handler.Abstract.NonBlocking() {
            @Override
            public boolean handle(Request request, Response response, Callback callback) {
                response.setStatus(request.getMethod().equals("POST") ? 201 : 200);
                response.getHeaders().put(HttpHeader.CONTENT_TYPE, "application/json; charset=utf-8");
                response.write(true, ByteBuffer.wrap(BODY), callback);
                return true;
            }
        });
        server.start();
    }

    int port() {
        return connector.getLocalPort();
    }

    @Override
    public void close() throws Exception {
        server.stop();
    }
}
