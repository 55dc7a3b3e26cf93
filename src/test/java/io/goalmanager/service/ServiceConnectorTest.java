package io.goalmanager.service;

import org.eclipse.jetty.io.Content;
import org.eclipse.jetty.server.Handler;
import org.eclipse.jetty.server.HttpConnectionFactory;
import org.eclipse.jetty.server.Response;
import org.eclipse.jetty.server.Server;
import org.eclipse.jetty.util.Callback;
import org.junit.jupiter.api.Test;

import java.net.InetSocketAddress;
import java.nio.charset.StandardCharsets;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * The service's connections read their socket again only when the selector says there is something
 * to read (after a read that took everything): the empty reads after each answer are skipped, and
 * nothing a client sends is lost or waits, whatever the pieces it sends it in.
 */
class ServiceConnectorTest {
    @Test
    void theReadsAfterAnAnswerAreLeftToTheSelector() throws Exception {
        try (ServiceFixture f = ServiceFixture.start(); RawHttp.Client c = new RawHttp.Client(f)) {
            long before = f.service.getReadsSkipped();
            for (int i = 0; i < 30; i++) {
                c.send(RawHttp.post("/goals", "{\"goal\": \"quick()\"}", c.host));
                assertThat(c.read().status()).isEqualTo(201);
            }
            // Jetty reads again after each answer (and once more when that finds nothing)
            assertThat(f.service.getReadsSkipped() - before).isGreaterThanOrEqualTo(30);
        }
    }

    @Test
    void aRequestSentInPiecesWithPausesIsAnsweredWhole() throws Exception {
        try (ServiceFixture f = ServiceFixture.start(); RawHttp.Client c = new RawHttp.Client(f)) {
            String request = RawHttp.post("/goals?wait=10000", "{\"goal\": \"quick()\"}", c.host);
            int headerEnd = request.indexOf("\r\n\r\n");
            // the request line, the rest of the headers, then the body, each after the server read the one before
            for (String piece : new String[] {request.substring(0, 20), request.substring(20, headerEnd + 4),
                    request.substring(headerEnd + 4)}) {
                c.send(piece);
                Thread.sleep(100);
            }
            RawHttp.Answer a = c.read();
            assertThat(a.status()).isEqualTo(201);
            assertThat(a.json().get("status").asText()).isEqualTo("SUCCEEDED");

            // and a request that comes a while after the answer
            Thread.sleep(200);
            c.send("GET /goals/" + a.json().get("id").asLong() + " HTTP/1.1\r\nHost: " + c.host + "\r\n\r\n");
            RawHttp.Answer again = c.read();
            assertThat(again.status()).isEqualTo(200);
            assertThat(again.json().get("status").asText()).isEqualTo("SUCCEEDED");
        }
    }

    /**
     * A handler that answers without reading the body (as the service does for a body of the wrong
     * type) leaves Jetty to take the body once the answer is out. A body that came after the read of
     * its headers is then in the socket and must be read: taken for a body not sent, Jetty would close
     * the connection with it unread, which resets the connection and can lose the answer.
     */
    @Test
    void aBodyThatCameAfterItsHeadersIsReadWhenTheAnswerIgnoredIt() throws Exception {
        CountDownLatch inHandler = new CountDownLatch(1);
        CountDownLatch bodySent = new CountDownLatch(1);
        Server server = new Server();
        ServiceConnector connector = new ServiceConnector(server, new HttpConnectionFactory());
        connector.setHost("127.0.0.1");
        server.addConnector(connector);
        server.setHandler(new Handler.Abstract() {
            @Override
            public boolean handle(org.eclipse.jetty.server.Request request, Response response, Callback callback)
                    throws Exception {
                if (request.getMethod().equals("POST")) {
                    inHandler.countDown();
                    bodySent.await(10, TimeUnit.SECONDS); // the body is in the socket now, unread
                }
                Content.Sink.write(response, true, "answered", callback);
                return true;
            }
        });
        server.start();
        try (RawHttp.Client c = new RawHttp.Client(new InetSocketAddress("127.0.0.1", connector.getLocalPort()))) {
            String request = RawHttp.post("/", "{\"ignored\": true}", c.host);
            int headerEnd = request.indexOf("\r\n\r\n") + 4;
            c.send(request.substring(0, headerEnd));
            assertThat(inHandler.await(10, TimeUnit.SECONDS)).isTrue();
            c.send(request.substring(headerEnd)); // on loopback, in the server's socket once written
            bodySent.countDown();
            RawHttp.Answer a = c.read();
            assertThat(a.status()).isEqualTo(200);
            assertThat(a.header("Connection")).as("kept alive").isNull();
            c.send("GET / HTTP/1.1\r\nHost: " + c.host + "\r\n\r\n");
            assertThat(c.read().body()).isEqualTo("answered");
        } finally {
            server.stop();
        }
    }

    @Test
    void requestsSentTogetherAreAllAnswered() throws Exception {
        try (ServiceFixture f = ServiceFixture.start(); RawHttp.Client c = new RawHttp.Client(f)) {
            StringBuilder many = new StringBuilder();
            for (int i = 0; i < 50; i++) {
                many.append(RawHttp.post("/goals", "{\"goal\": \"quick()\"}", c.host));
            }
            c.send(many.toString());
            for (int i = 0; i < 50; i++) {
                assertThat(c.read().status()).as("answer %d", i).isEqualTo(201);
            }
        }
    }
}
