package io.goalmanager.service;

import org.junit.jupiter.api.Test;

import java.io.BufferedInputStream;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.Socket;
import java.nio.charset.StandardCharsets;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * The service's connections read their socket again only when the selector says there is something
 * to read (after a read that took everything): the empty reads after each answer are skipped, and
 * nothing a client sends is lost or waits, whatever the pieces it sends it in.
 */
class ServiceConnectorTest {
    private static void send(OutputStream out, String text) throws java.io.IOException {
        out.write(text.getBytes(StandardCharsets.UTF_8));
        out.flush();
    }

    private static String post(String path, String body, String host) {
        return "POST " + path + " HTTP/1.1\r\nHost: " + host + "\r\nContent-Type: application/json\r\nContent-Length: "
                + body.getBytes(StandardCharsets.UTF_8).length + "\r\n\r\n" + body;
    }

    @Test
    void theReadsAfterAnAnswerAreLeftToTheSelector() throws Exception {
        try (ServiceFixture f = ServiceFixture.start();
             Socket s = new Socket(f.service.getAddress().getAddress(), f.service.getPort())) {
            s.setSoTimeout(15_000);
            String host = "127.0.0.1:" + f.service.getPort();
            OutputStream out = s.getOutputStream();
            InputStream in = new BufferedInputStream(s.getInputStream());
            long before = f.service.getReadsSkipped();
            for (int i = 0; i < 30; i++) {
                send(out, post("/goals", "{\"goal\": \"quick()\"}", host));
                assertThat(RawHttp.read(in).status()).isEqualTo(201);
            }
            // Jetty reads again after each answer (and once more when that finds nothing)
            assertThat(f.service.getReadsSkipped() - before).isGreaterThanOrEqualTo(30);
        }
    }

    @Test
    void aRequestSentInPiecesWithPausesIsAnsweredWhole() throws Exception {
        try (ServiceFixture f = ServiceFixture.start();
             Socket s = new Socket(f.service.getAddress().getAddress(), f.service.getPort())) {
            s.setSoTimeout(15_000);
            String host = "127.0.0.1:" + f.service.getPort();
            OutputStream out = s.getOutputStream();
            InputStream in = new BufferedInputStream(s.getInputStream());
            String request = post("/goals?wait=10000", "{\"goal\": \"quick()\"}", host);
            int headerEnd = request.indexOf("\r\n\r\n");
            // the request line, the rest of the headers, then the body, each after the server read the one before
            for (String piece : new String[] {request.substring(0, 20), request.substring(20, headerEnd + 4),
                    request.substring(headerEnd + 4)}) {
                send(out, piece);
                Thread.sleep(100);
            }
            RawHttp.Answer a = RawHttp.read(in);
            assertThat(a.status()).isEqualTo(201);
            assertThat(a.json().get("status").asText()).isEqualTo("SUCCEEDED");

            // and a request that comes a while after the answer
            Thread.sleep(200);
            send(out, "GET /goals/" + a.json().get("id").asLong() + " HTTP/1.1\r\nHost: " + host + "\r\n\r\n");
            RawHttp.Answer again = RawHttp.read(in);
            assertThat(again.status()).isEqualTo(200);
            assertThat(again.json().get("status").asText()).isEqualTo("SUCCEEDED");
        }
    }

    @Test
    void requestsSentTogetherAreAllAnswered() throws Exception {
        try (ServiceFixture f = ServiceFixture.start();
             Socket s = new Socket(f.service.getAddress().getAddress(), f.service.getPort())) {
            s.setSoTimeout(15_000);
            String host = "127.0.0.1:" + f.service.getPort();
            OutputStream out = s.getOutputStream();
            InputStream in = new BufferedInputStream(s.getInputStream());
            StringBuilder many = new StringBuilder();
            for (int i = 0; i < 50; i++) {
                many.append(post("/goals", "{\"goal\": \"quick()\"}", host));
            }
            send(out, many.toString());
            for (int i = 0; i < 50; i++) {
                assertThat(RawHttp.read(in).status()).as("answer %d", i).isEqualTo(201);
            }
        }
    }
}
