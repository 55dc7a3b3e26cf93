package io.goalmanager.service;

import com.fasterxml.jackson.databind.JsonNode;
import io.goalmanager.GoalManagerImpl;
import io.goalmanager.testsupport.LiveThreads;
import io.goalmanager.testsupport.LogCapture;
import org.apache.logging.log4j.LogManager;
import org.apache.logging.log4j.core.LoggerContext;
import org.apache.logging.log4j.core.config.LoggerConfig;
import org.junit.jupiter.api.Test;


import java.net.http.HttpResponse;
import java.util.List;
import java.util.Set;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import java.util.function.Supplier;
import java.util.stream.Collectors;

import static io.goalmanager.service.ServiceFixture.json;
import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

/** Threads, independence of two services in one JVM, and stopping. */
class ServiceLifecycleTest {

    @Test
    void everyThreadIsNamedAndStopsOnClose() throws Exception {
        Set<Thread> before = Set.copyOf(Thread.getAllStackTraces().keySet());
        ServiceFixture f = ServiceFixture.start();
        String prefix = "gm-self-http-" + f.service.getPort() + "-";
        try {
            f.awaitGoal(f.submit("quick()"));
            assertThat(f.get("/goals").statusCode()).isEqualTo(200);
            // Jetty's threads: the pool (acceptor and selector included) and the scheduler
            assertThat(LiveThreads.named(prefix)).anyMatch(n -> n.startsWith(prefix + "worker-"))
                    .anyMatch(n -> n.startsWith(prefix + "timer-")).anyMatch(n -> n.contains("-acceptor-"));
            // the goal manager's threads are "gm-self-..." too; the HTTP client's are the test's own
            assertThat(Thread.getAllStackTraces().keySet().stream().filter(t -> !before.contains(t) && t.isAlive())
                    .map(Thread::getName).filter(n -> !n.startsWith("gm-self-") && !n.startsWith("HttpClient-")))
                    .as("threads without the service's name").isEmpty();
        } finally {
            f.close();
        }
        long deadline = System.currentTimeMillis() + 3_000;
        while (!LiveThreads.named(prefix).isEmpty() && System.currentTimeMillis() < deadline) {
            Thread.sleep(20);
        }
        assertThat(LiveThreads.named(prefix)).isEmpty();
    }

    @Test
    void twoServicesInOneJvmShareNothing() {
        try (ServiceFixture a = ServiceFixture.start(); ServiceFixture b = ServiceFixture.start(c -> c.token("b"))) {
            assertThat(a.service.getPort()).isNotEqualTo(b.service.getPort());
            long id = a.submit("at(self,a_room)");
            a.awaitGoal(id);
            assertThat(a.gm.getStateMachine().holds("at(self,a_room)")).isTrue();
            assertThat(b.gm.getStateMachine().holds("at(self,a_room)")).isFalse();
            assertThat(a.get("/goals").statusCode()).isEqualTo(200);
            assertThat(b.get("/goals").statusCode()).as("b has its own token").isEqualTo(401);
            b.service.close();
            assertThat(a.get("/goals/" + id).statusCode()).as("a serves on after b stopped").isEqualTo(200);
        }
    }

    @Test
    void closeAnswersParkedLongPollsAtOnce() throws Exception {
        ServiceFixture f = ServiceFixture.start();
        try {
            long id = f.submit("sleepy(20000)");
            CompletableFuture<HttpResponse<String>> poll = CompletableFuture.supplyAsync(() -> f.get("/goals/" + id + "?wait=60000"));
            long deadline = System.currentTimeMillis() + 5_000;
            while (f.service.getParkedRequests() == 0 && System.currentTimeMillis() < deadline) {
                Thread.sleep(10);
            }
            long t0 = System.nanoTime();
            f.service.close();
            HttpResponse<String> r = poll.get(5, TimeUnit.SECONDS);
            assertThat((System.nanoTime() - t0) / 1_000_000).isLessThan(3_000);
            assertThat(r.statusCode()).isEqualTo(200);
            assertThat(json(r).get("status").asText()).isIn("PENDING", "ACTIVE");
        } finally {
            f.close();
        }
    }

    @Test
    void afterStopAcceptingRequestsGet503() {
        try (ServiceFixture f = ServiceFixture.start()) {
            f.service.stopAccepting();
            HttpResponse<String> r = f.get("/goals");
            assertThat(r.statusCode()).isEqualTo(503);
            assertThat(json(r).get("error").asText()).contains("stopping");
        }
    }

    @Test
    void submittingToAClosedGoalManagerIs503() {
        try (ServiceFixture f = ServiceFixture.start()) {
            f.gm.close();
            HttpResponse<String> r = f.post("/goals", "{\"goal\": \"quick()\"}");
            assertThat(r.statusCode()).isEqualTo(503);
        }
    }

    @Test
    void aPortInUseIsAClearError() throws Exception {
        try (ServiceFixture f = ServiceFixture.start(); GoalManagerImpl other = GoalManagerImpl.builder().build()) {
            ServiceConfig taken = ServiceConfig.builder().port(f.service.getPort()).accessLog(false).build();
            assertThatThrownBy(() -> AgentService.start(other, taken)).isInstanceOf(java.net.BindException.class);
        }
    }

    @Test
    void accessLogLinesCarryTheGoal() throws InterruptedException {
        // the logger and its level come from the jar's log4j2.xml; the capture keeps its lines off the console
        LoggerContext lc = (LoggerContext) LogManager.getContext(false);
        LoggerConfig access = lc.getConfiguration().getLoggerConfig(AgentService.ACCESS_LOGGER);
        assertThat(access.getName()).as("configured in log4j2.xml").isEqualTo(AgentService.ACCESS_LOGGER);
        try (LogCapture log = LogCapture.of(AgentService.ACCESS_LOGGER);
             ServiceFixture f = ServiceFixture.start(c -> c.accessLog(true))) {
            Supplier<String> lines = () -> log.events().stream().map(e -> String.format("%-5s ", e.getLevel())
                    + (e.getContextData().containsKey("goal") ? "[goal " + e.getContextData().getValue("goal") + "] " : "")
                    + e.getMessage().getFormattedMessage() + "\n").collect(Collectors.joining());
            long id = f.submit("quick()");
            f.awaitGoal(id);
            f.get("/nowhere");
            // a line is written once its answer is out, so the client may be faster than the log
            List<String> expected = List.of("INFO  [goal " + id + "] 127.0.0.1 \"POST /goals\" 201 ",
                    "INFO  [goal " + id + "] 127.0.0.1 \"GET /goals/" + id + "?wait=10000\" 200 ",
                    "INFO  127.0.0.1 \"GET /nowhere\" 404 ");
            long deadline = System.currentTimeMillis() + 5_000;
            while (!expected.stream().allMatch(lines.get()::contains) && System.currentTimeMillis() < deadline) {
                Thread.sleep(5);
            }
            assertThat(lines.get()).contains(expected);
        }
    }
}
