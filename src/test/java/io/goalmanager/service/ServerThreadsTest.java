package io.goalmanager.service;

import org.junit.jupiter.api.Test;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * A connection whose answer a goal thread wrote is read on by the selector (no worker woken for it),
 * and goes on serving its client: the next request, and requests the client sent before the answer.
 */
class ServerThreadsTest {
    @Test
    void aConnectionAnsweredByAGoalThreadIsResumedOnTheSelectorAndKeepsServing() throws Exception {
        try (ServiceFixture f = ServiceFixture.start(); RawHttp.Client c = new RawHttp.Client(f)) {
            String host = c.host;
            long before = f.service.getResumedOnSelector();
            for (int i = 0; i < 20; i++) {
                // parked until its goal ends (a 20 ms sleep), then answered by the goal's thread
                c.send(RawHttp.post("/goals?wait=10000", "{\"goal\": \"sleepy(20)\"}", host));
                RawHttp.Answer a = c.read();
                assertThat(a.status()).isEqualTo(201);
                assertThat(a.json().get("status").asText()).isEqualTo("SUCCEEDED");
            }
            assertThat(f.service.getResumedOnSelector() - before).isPositive();

            // sent before the long poll's answer: waits in the connection's buffer, then is answered in turn
            c.send(RawHttp.post("/goals?wait=10000", "{\"goal\": \"sleepy(50)\"}", host)
                    + "GET /goals/1 HTTP/1.1\r\nHost: " + host + "\r\n\r\n");
            RawHttp.Answer waited = c.read();
            RawHttp.Answer next = c.read();
            assertThat(waited.status()).isEqualTo(201);
            assertThat(waited.json().get("status").asText()).isEqualTo("SUCCEEDED");
            assertThat(next.status()).isEqualTo(200);
            assertThat(next.json().get("id").asLong()).isEqualTo(1);
        }
    }

    @Test
    void goalsSubmittedOnTheSelectorWakeTheirGoalThreadAtTheEndOfItsPass() throws Exception {
        try (ServiceFixture f = ServiceFixture.start(); RawHttp.Client c = new RawHttp.Client(f)) {
            String host = c.host;
            long before = f.service.getWakeUpsAtPassEnd();
            int goals = 20;
            for (int i = 0; i < goals; i++) {
                c.send(RawHttp.post("/goals", "{\"goal\": \"sleepy(1)\"}", host));
                RawHttp.Answer a = c.read();
                assertThat(a.status()).isEqualTo(201);
                long id = a.json().get("id").asLong();
                c.send("GET /goals/" + id + "?wait=10000 HTTP/1.1\r\nHost: " + host + "\r\n\r\n");
                RawHttp.Answer done = c.read();
                assertThat(done.json().get("status").asText()).isEqualTo("SUCCEEDED");
            }
            long handedOn = f.service.getWakeUpsAtPassEnd() - before;
            if (f.gm.getEnvironment().getExecutor().kind() == io.goalmanager.execution.GoalThreads.Kind.PLATFORM) {
                // each goal started, its wake-up left to the selector's pass (at most one per goal)
                assertThat(handedOn).isBetween(1L, (long) goals);
            } else {
                assertThat(handedOn).as("a virtual goal thread starts at once").isZero();
            }
        }
    }
}
