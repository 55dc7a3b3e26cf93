package io.goalmanager.service;

import com.fasterxml.jackson.databind.JsonNode;
import io.goalmanager.belief.PrologBelief;
import io.goalmanager.belief.PrologLimits;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

import java.net.http.HttpResponse;
import java.util.ArrayList;
import java.util.List;

import static io.goalmanager.service.ServiceFixture.json;
import static org.assertj.core.api.Assertions.assertThat;

/** {@code /goals}: submit, read, long poll, list, cancel, suspend, resume, context, and the 400/404/409 answers. */
class GoalApiTest {
    private static ServiceFixture f;

    @BeforeAll
    static void start() {
        f = ServiceFixture.start();
    }

    @AfterAll
    static void stop() {
        f.close();
    }

    @Test
    void submitAnswers201WithIdStatusAndLocation() {
        HttpResponse<String> r = f.post("/goals", "{\"goal\": \"quick()\", \"type\": \"ACT\"}");
        assertThat(r.statusCode()).isEqualTo(201);
        JsonNode n = json(r);
        assertThat(n.get("id").isIntegralNumber()).isTrue();
        assertThat(n.get("status").asText()).isIn("PENDING", "ACTIVE", "SUCCEEDED");
        assertThat(r.headers().firstValue("Location")).contains("/goals/" + n.get("id").asLong());
        assertThat(r.headers().firstValue("Content-Type").orElse("")).startsWith("application/json");
    }

    @Test
    void goalObjectHasEveryField() {
        long id = f.submit("quick()");
        JsonNode g = f.awaitGoal(id);
        assertThat(g.get("id").asLong()).isEqualTo(id);
        assertThat(g.get("goal").asText()).isEqualTo("quick()");
        assertThat(g.get("actor").asText()).isEqualTo("self");
        assertThat(g.get("type").asText()).isEqualTo("ACT");
        assertThat(g.get("status").asText()).isEqualTo("SUCCEEDED");
        assertThat(g.get("actionStatus").asText()).isEqualTo("SUCCESS");
        assertThat(g.get("failCondition").isNull()).isTrue();
        long submitted = g.get("submitted").asLong();
        assertThat(submitted).isPositive();
        assertThat(g.get("started").asLong()).isGreaterThanOrEqualTo(submitted);
        assertThat(g.get("ended").asLong()).isGreaterThanOrEqualTo(g.get("started").asLong());
    }

    @Test
    void pendingTimesAreNullUntilTheyHappen() {
        long id = f.submit("sleepy(2000)");
        JsonNode g = json(f.get("/goals/" + id));
        assertThat(g.get("ended").isNull()).isTrue();
        f.post("/goals/" + id + "/cancel", "");
    }

    @Test
    void longPollAnswersWhenTheGoalEnds() {
        long id = f.submit("sleepy(300)");
        long t0 = System.nanoTime();
        JsonNode g = json(f.get("/goals/" + id + "?wait=10000"));
        long ms = (System.nanoTime() - t0) / 1_000_000;
        assertThat(g.get("status").asText()).isEqualTo("SUCCEEDED");
        assertThat(ms).isBetween(150L, 5_000L);
    }

    @Test
    void longPollAnswersWhenTheWaitIsOverWhileTheGoalRuns() {
        long id = f.submit("sleepy(10000)");
        long t0 = System.nanoTime();
        JsonNode g = json(f.get("/goals/" + id + "?wait=300"));
        long ms = (System.nanoTime() - t0) / 1_000_000;
        assertThat(g.get("status").asText()).isIn("PENDING", "ACTIVE");
        assertThat(ms).isBetween(250L, 3_000L);
        f.post("/goals/" + id + "/cancel", "");
    }

    @Test
    void severalLongPollsOfOneGoalAreEachAnsweredOnceAndNoneStaysParked() throws Exception {
        long id = f.submit("sleepy(600)");
        java.util.concurrent.ExecutorService pool = java.util.concurrent.Executors.newFixedThreadPool(4);
        try {
            List<java.util.concurrent.Future<JsonNode>> polls = new ArrayList<>();
            for (int i = 0; i < 3; i++) {
                polls.add(pool.submit(() -> json(f.get("/goals/" + id + "?wait=10000"))));
            }
            // one that gives up while the goal runs: its timer answers it, the others stay parked
            JsonNode early = pool.submit(() -> json(f.get("/goals/" + id + "?wait=100"))).get(5, java.util.concurrent.TimeUnit.SECONDS);
            assertThat(early.get("status").asText()).isIn("PENDING", "ACTIVE");
            for (java.util.concurrent.Future<JsonNode> p : polls) {
                assertThat(p.get(10, java.util.concurrent.TimeUnit.SECONDS).get("status").asText()).isEqualTo("SUCCEEDED");
            }
            long deadline = System.currentTimeMillis() + 5_000;
            while (f.service.getParkedRequests() > 0 && System.currentTimeMillis() < deadline) {
                Thread.sleep(10);
            }
            assertThat(f.service.getParkedRequests()).isZero();
        } finally {
            pool.shutdownNow();
        }
    }

    @Test
    void submitWithWaitAnswersWithTheEndedGoalInOneRoundTrip() {
        HttpResponse<String> r = f.post("/goals?wait=10000", "{\"goal\": \"sleepy(100)\"}");
        assertThat(r.statusCode()).isEqualTo(201);
        JsonNode g = json(r);
        assertThat(g.get("status").asText()).isEqualTo("SUCCEEDED");
        assertThat(g.get("goal").asText()).isEqualTo("sleepy(100)");
        assertThat(r.headers().firstValue("Location")).contains("/goals/" + g.get("id").asLong());
        HttpResponse<String> still = f.post("/goals?wait=100", "{\"goal\": \"sleepy(5000)\"}");
        assertThat(json(still).get("status").asText()).isIn("PENDING", "ACTIVE");
        f.post("/goals/" + json(still).get("id").asLong() + "/cancel", "");
    }

    @Test
    void listGivesEveryGoalInSubmissionOrderAndFiltersByStatus() {
        long a = f.submit("quick()");
        long b = f.submit("broken()");
        f.awaitGoal(a);
        f.awaitGoal(b);
        HttpResponse<String> r = f.get("/goals");
        assertThat(r.statusCode()).isEqualTo(200);
        List<Long> ids = new ArrayList<>();
        json(r).forEach(n -> ids.add(n.get("id").asLong()));
        assertThat(ids).contains(a, b).isSorted();
        JsonNode last = json(f.get("/goals?limit=1"));
        assertThat(last.size()).isEqualTo(1);
        assertThat(last.get(0).get("id").asLong()).isEqualTo(ids.get(ids.size() - 1));
        JsonNode failed = json(f.get("/goals?status=FAILED"));
        List<Long> failedIds = new ArrayList<>();
        failed.forEach(n -> {
            assertThat(n.get("status").asText()).isEqualTo("FAILED");
            failedIds.add(n.get("id").asLong());
        });
        assertThat(failedIds).contains(b).doesNotContain(a);
        assertThat(f.get("/goals?status=DONE").statusCode()).isEqualTo(400);
    }

    @Test
    void failedGoalCarriesItsFailCondition() {
        JsonNode g = f.awaitGoal(f.submit("broken()"));
        assertThat(g.get("status").asText()).isEqualTo("FAILED");
        assertThat(g.get("actionStatus").asText()).isEqualTo("FAIL");
        assertThat(g.get("failCondition").asText()).isEqualTo("broken(arm)");
    }

    @Test
    void stateGoalRunsTheActionWhoseEffectReachesIt() {
        JsonNode g = f.awaitGoal(f.submit("at(self,kitchen)"));
        assertThat(g.get("status").asText()).isEqualTo("SUCCEEDED");
        assertThat(f.gm.getStateMachine().holds("at(self,kitchen)")).isTrue();
    }

    @Test
    void simulatedGoalReportsItsFinalFactsAndLeavesTheRealStateAlone() {
        HttpResponse<String> r = f.post("/goals", "{\"goal\": \"at(self,garden)\", \"type\": \"SIMULATE\"}");
        assertThat(r.statusCode()).isEqualTo(201);
        JsonNode g = f.awaitGoal(json(r).get("id").asLong());
        assertThat(g.get("type").asText()).isEqualTo("SIMULATE");
        assertThat(g.get("status").asText()).isEqualTo("SUCCEEDED");
        List<String> facts = new ArrayList<>();
        g.get("simulatedFacts").forEach(n -> facts.add(n.asText()));
        assertThat(facts).contains("at(self,garden)");
        assertThat(f.gm.getStateMachine().holds("at(self,garden)")).isFalse();
    }

    @Test
    void aSimulatedStateOfMoreFactsThanAListingGivesIsNotListed() {
        PrologBelief belief = (PrologBelief) f.gm.getStateMachine().getBelief();
        PrologLimits before = belief.getLimits();
        int extra = 30;
        belief.setLimits(before.withMaxSolutions(belief.size() + extra));
        try {
            for (int i = 0; i <= extra; i++) {
                f.gm.getStateMachine().assertFact("marker(m" + i + ")");
            }
            HttpResponse<String> r = f.post("/goals?wait=5000", "{\"goal\": \"at(self,garden)\", \"type\": \"SIMULATE\"}");
            JsonNode g = json(r);
            assertThat(g.get("status").asText()).isEqualTo("SUCCEEDED");
            assertThat(g.has("simulatedFacts")).isFalse();
            // the copy's bound is its original's: more facts than that are not listed
            assertThat(g.get("simulatedFactsOmitted").asText()).startsWith("the simulated state holds ")
                    .endsWith(" facts, more than a listing gives (" + belief.getLimits().maxSolutions() + ")");
        } finally {
            f.gm.getStateMachine().retractFact("marker(X)");
            belief.setLimits(before);
        }
    }

    @Test
    void aSimulatedGoalSubmittedWithWaitIsAnsweredWithItsFinalFacts() {
        // the long poll of a SIMULATE goal is answered on a handler thread (its facts are read and sorted there)
        HttpResponse<String> r = f.post("/goals?wait=5000", "{\"goal\": \"at(self,garden)\", \"type\": \"SIMULATE\"}");
        assertThat(r.statusCode()).isEqualTo(201);
        JsonNode g = json(r);
        assertThat(g.get("status").asText()).isEqualTo("SUCCEEDED");
        List<String> facts = new ArrayList<>();
        g.get("simulatedFacts").forEach(n -> facts.add(n.asText()));
        assertThat(facts).contains("at(self,garden)");
    }

    @Test
    void cancelStopsARunningGoal() {
        long id = f.submit("sleepy(20000)");
        HttpResponse<String> r = f.post("/goals/" + id + "/cancel?wait=5000", "");
        assertThat(r.statusCode()).isEqualTo(200);
        assertThat(json(r).get("id").asLong()).isEqualTo(id);
        assertThat(json(r).get("status").asText()).isEqualTo("CANCELED");
    }

    @Test
    void suspendAndResumeAnActiveGoal() throws InterruptedException {
        long id = f.submit("sleepy(400)");
        awaitStatus(id, "ACTIVE");
        HttpResponse<String> s = f.post("/goals/" + id + "/suspend", "");
        assertThat(s.statusCode()).isEqualTo(200);
        assertThat(json(s).get("id").asLong()).isEqualTo(id);
        awaitStatus(id, "SUSPENDED");
        HttpResponse<String> r = f.post("/goals/" + id + "/resume", "");
        assertThat(r.statusCode()).isEqualTo(200);
        assertThat(f.awaitGoal(id).get("status").asText()).isEqualTo("SUCCEEDED");
    }

    @Test
    void controllingAnEndedGoalIsAConflict() {
        long id = f.submit("quick()");
        f.awaitGoal(id);
        for (String what : List.of("cancel", "suspend", "resume")) {
            HttpResponse<String> r = f.post("/goals/" + id + "/" + what, "");
            assertThat(r.statusCode()).as(what).isEqualTo(409);
            assertThat(json(r).get("error").asText()).contains("goal " + id).contains("SUCCEEDED");
        }
    }

    @Test
    void unknownGoalsAre404() {
        for (String path : List.of("/goals/999999", "/goals/abc", "/goals/999999/context")) {
            HttpResponse<String> r = f.get(path);
            assertThat(r.statusCode()).as(path).isEqualTo(404);
            assertThat(json(r).get("error").asText()).as(path).contains("no goal");
        }
        assertThat(f.post("/goals/999999/cancel", "").statusCode()).isEqualTo(404);
    }

    @Test
    void contextTreeShowsTheActionsAGoalRan() {
        long id = f.submit("at(self,hall)");
        f.awaitGoal(id);
        HttpResponse<String> r = f.get("/goals/" + id + "/context");
        assertThat(r.statusCode()).isEqualTo(200);
        JsonNode root = json(r);
        assertThat(root.get("kind").asText()).isEqualTo("GOAL");
        assertThat(root.get("goalId").asLong()).isEqualTo(id);
        JsonNode action = root.get("children").get(0);
        assertThat(action.get("kind").asText()).isEqualTo("ACTION");
        assertThat(action.get("text").asText()).isEqualTo("goTo(self,hall)");
        assertThat(action.get("status").asText()).isEqualTo("SUCCESS");
    }

    @Test
    void badSubmissionsAre400WithAPreciseMessage() {
        assertError(f.post("/goals", "{\"goal\": \"quick()\""), "malformed JSON at line 1");
        assertError(f.post("/goals", "{\"goal\": 42}"), "field \"goal\" must be a string, got a number");
        assertError(f.post("/goals", "{\"goal\": \"quick()\", \"type\": 1}"), "field \"type\" must be a string");
        assertError(f.post("/goals", "{\"goal\": \"quick()\", \"type\": \"DREAM\"}"), "must be ACT or SIMULATE");
        assertError(f.post("/goals", "{\"goal\": \"quick()\", \"priority\": 3}"), "unknown field \"priority\"");
        assertError(f.post("/goals", "{\"goal\": \"at(self,\"}"), "at column 9");
        assertError(f.post("/goals", "{}"), "missing field \"goal\"");
        assertError(f.post("/goals", ""), "empty");
        assertError(f.post("/goals", "[\"quick()\"]"), "must be a JSON object, got an array");
        assertError(f.post("/goals", "{\"goal\": \"a()\", \"goal\": \"b()\"}"), "Duplicate field");
        assertError(f.post("/goals", "{\"goal\": \"quick()\"} {}"), "malformed JSON");
        String deep = "p(".repeat(100_000) + "a" + ")".repeat(100_000);
        assertError(f.post("/goals", "{\"goal\": \"" + deep + "\"}"), "nested too deeply");
        assertThat(f.get("/goals?limit=1").statusCode()).as("the server goes on").isEqualTo(200);
        assertError(f.get("/goals/1?wait=soon"), "wait must be a whole number");
        assertError(f.get("/goals?limit=x"), "limit must be a whole number");
        assertError(f.get("/goals/1?wait=-5"), "must not be negative");
    }

    private static void assertError(HttpResponse<String> r, String fragment) {
        assertThat(r.statusCode()).as(r.body()).isEqualTo(400);
        assertThat(json(r).get("error").asText()).contains(fragment);
    }

    private static void awaitStatus(long id, String status) throws InterruptedException {
        long deadline = System.currentTimeMillis() + 5_000;
        while (System.currentTimeMillis() < deadline) {
            if (json(f.get("/goals/" + id)).get("status").asText().equals(status)) {
                return;
            }
            Thread.sleep(10);
        }
        throw new AssertionError("goal " + id + " never became " + status);
    }
}
