package io.goalmanager.service;

import org.junit.jupiter.api.Test;

import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.InetSocketAddress;
import java.net.Socket;
import java.net.SocketTimeoutException;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

import static io.goalmanager.service.ServiceFixture.json;
import static org.assertj.core.api.Assertions.assertThat;

/** The token, the body limit, and clients that never finish their request. */
class LimitsAndAuthTest {

    @Test
    void withATokenEveryRequestNeedsIt() {
        try (ServiceFixture f = ServiceFixture.start(c -> c.token("s3cret"))) {
            HttpResponse<String> none = f.get("/goals");
            assertThat(none.statusCode()).isEqualTo(401);
            assertThat(none.headers().firstValue("WWW-Authenticate").orElse("")).startsWith("Bearer");
            assertThat(json(none).get("error").asText()).contains("missing");
            HttpResponse<String> wrong = f.send(f.request("/goals").header("Authorization", "Bearer guess"));
            assertThat(wrong.statusCode()).isEqualTo(401);
            assertThat(json(wrong).get("error").asText()).contains("wrong");
            // unknown paths too: a caller without the token learns nothing
            assertThat(f.get("/nowhere").statusCode()).isEqualTo(401);
            HttpResponse<String> right = f.send(f.request("/goals").header("Authorization", "Bearer s3cret"));
            assertThat(right.statusCode()).isEqualTo(200);
            HttpResponse<String> post = f.send(f.request("/goals").header("Authorization", "Bearer s3cret").header("Content-Type", "application/json")
                    .POST(HttpRequest.BodyPublishers.ofString("{\"goal\": \"quick()\"}")));
            assertThat(post.statusCode()).isEqualTo(201);
        }
    }

    @Test
    void aBodyOverOneMebibyteIs413() {
        try (ServiceFixture f = ServiceFixture.start()) {
            byte[] big = new byte[2 << 20];
            Arrays.fill(big, (byte) ' ');
            HttpResponse<String> r = f.send(f.request("/goals").header("Content-Type", "application/json").POST(HttpRequest.BodyPublishers.ofByteArray(big)));
            assertThat(r.statusCode()).isEqualTo(413);
            assertThat(json(r).get("error").asText()).contains("larger than 1048576 bytes");
            // without a length (chunked): read up to the limit, then refused
            HttpResponse<String> chunked = f.send(f.request("/goals").header("Content-Type", "application/json").POST(HttpRequest.BodyPublishers.ofInputStream(
                    () -> new java.io.ByteArrayInputStream(big))));
            assertThat(chunked.statusCode()).isEqualTo(413);
            // the server is fine afterwards
            assertThat(f.get("/goals").statusCode()).isEqualTo(200);
        }
    }

    @Test
    void aBodyOfExactlyOneMebibyteIsAccepted() {
        try (ServiceFixture f = ServiceFixture.start()) {
            String json = "{\"goal\": \"quick()\"}";
            byte[] body = new byte[1 << 20];
            Arrays.fill(body, (byte) ' ');
            byte[] j = json.getBytes(StandardCharsets.UTF_8);
            System.arraycopy(j, 0, body, 0, j.length);
            HttpResponse<String> r = f.send(f.request("/goals").header("Content-Type", "application/json").POST(HttpRequest.BodyPublishers.ofByteArray(body)));
            assertThat(r.statusCode()).isEqualTo(201);
        }
    }

    @Test
    void clientsThatNeverFinishTheirRequestDoNotBlockOthers() throws IOException {
        int workers = 2;
        try (ServiceFixture f = ServiceFixture.start(c -> c.workerThreads(workers).requestTimeoutMillis(1_000))) {
            InetSocketAddress addr = f.service.getAddress();
            List<Socket> slow = new ArrayList<>();
            try {
                // more stalled clients than worker threads: half a request line, half a header, half a body
                String[] partial = {"GET /goa", "GET /goals HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Wait",
                    "POST /goals HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\nContent-Length: 100\r\n\r\n{\"goal\"", "P"};
                for (String p : partial) {
                    Socket s = new Socket();
                    s.connect(addr, 2_000);
                    s.getOutputStream().write(p.getBytes(StandardCharsets.US_ASCII));
                    s.getOutputStream().flush();
                    slow.add(s);
                }
                long t0 = System.nanoTime();
                HttpResponse<String> r = f.get("/goals");
                long ms = (System.nanoTime() - t0) / 1_000_000;
                assertThat(r.statusCode()).isEqualTo(200);
                assertThat(ms).as("served while stalled clients hold connections").isLessThan(5_000);
                for (int i = 0; i < 20; i++) {
                    assertThat(f.get("/goals").statusCode()).isEqualTo(200);
                }
                // the stalled connections are closed by the server once the request timeout passed
                for (Socket s : slow) {
                    s.setSoTimeout(5_000);
                    assertThat(closedByServer(s)).isTrue();
                }
            } finally {
                for (Socket s : slow) {
                    s.close();
                }
            }
        }
    }

    @Test
    void aClientThatConnectsAndSendsNothingIsHarmless() throws IOException {
        try (ServiceFixture f = ServiceFixture.start(c -> c.workerThreads(1))) {
            try (Socket idle = new Socket()) {
                idle.connect(f.service.getAddress(), 2_000);
                assertThat(f.get("/goals").statusCode()).isEqualTo(200);
            }
        }
    }

    /** True when the server closed the socket (end of stream or reset), false if it stayed open. */
    private static boolean closedByServer(Socket s) throws IOException {
        InputStream in = s.getInputStream();
        try {
            while (true) {
                int b = in.read();
                if (b < 0) {
                    return true;
                }
            }
        } catch (SocketTimeoutException e) {
            return false;
        } catch (IOException e) {
            return true; // reset
        }
    }

    @Test
    void malformedRequestLineIsRefusedByTheServer() throws IOException {
        try (ServiceFixture f = ServiceFixture.start(); Socket s = new Socket()) {
            s.connect(f.service.getAddress(), 2_000);
            s.setSoTimeout(5_000);
            OutputStream out = s.getOutputStream();
            out.write("NONSENSE\r\n\r\n".getBytes(StandardCharsets.US_ASCII));
            out.flush();
            String answer = new String(s.getInputStream().readAllBytes(), StandardCharsets.US_ASCII);
            assertThat(answer).startsWith("HTTP/1.1 400");
        }
    }
}
