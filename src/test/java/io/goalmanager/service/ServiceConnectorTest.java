package io.goalmanager.service;

import org.junit.jupiter.api.Test;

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
