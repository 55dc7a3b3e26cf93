package io.goalmanager.remote;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import io.goalmanager.GoalManagerImpl;
import io.goalmanager.db.ActionEntry;
import io.goalmanager.editor.ActionTreeProbe;
import io.goalmanager.execution.ContextRecord;
import io.goalmanager.goal.ActionStatus;
import io.goalmanager.goal.Goal;
import io.goalmanager.goal.GoalStatus;
import io.goalmanager.service.AgentService;
import io.goalmanager.service.ServiceConfig;
import io.goalmanager.state.StateChange;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.net.URI;
import java.net.URISyntaxException;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * {@link RemoteRobot} attached from a second JVM: its actions are in the database (and in
 * {@code GET /actions}), the selector chooses them, and goals using them end exactly as they do
 * with the same component in the Goal Manager's own process (the life cycle of docs/semantics.md#lifecycle:
 * observers, return values, failures, timeouts, overall conditions, cancel, suspend). 100 goals
 * in parallel go through the one remote component.
 */
class RemoteLifecycleTest {
    private static final ObjectMapper JSON = new ObjectMapper();

    @TempDir
    static Path dir;
    private static GoalManagerImpl remote;
    private static GoalManagerImpl local;
    private static AgentService service;
    private static ComponentProcess child;
    private static final ByteArrayOutputStream localEvents = new ByteArrayOutputStream();

    @BeforeAll
    static void start() throws Exception {
        Path script = script("robot.asl");
        remote = GoalManagerImpl.builder().dbFile(script).grpcPort(0).build();
        local = GoalManagerImpl.builder().dbFile(script)
                .component(new RemoteRobot(new PrintStream(localEvents, true, StandardCharsets.UTF_8))).build();
        child = ComponentProcess.start(dir, "localhost:" + remote.getRemoteServer().getPort(),
                RemoteRobot.class.getName(), "-suspendable", "steps");
        service = AgentService.start(remote, ServiceConfig.builder().port(0).accessLog(false).build());
        child.awaitAttached(1, 60_000);
    }

    @AfterAll
    static void stop() throws Exception {
        if (child != null) {
            child.close();
        }
        if (service != null) {
            service.close();
        }
        if (remote != null) {
            remote.close();
        }
        if (local != null) {
            local.close();
        }
    }

    static Path script(String name) throws URISyntaxException {
        return Path.of(RemoteLifecycleTest.class.getResource("/asl/remote/" + name).toURI());
    }

    // ------------------------------------------------------------------ the database

    @Test
    void theRemoteActionsAreInGetActionsWithEverythingTheAnnotationsSay() throws Exception {
        HttpResponse<String> r = HttpClient.newHttpClient().send(HttpRequest.newBuilder(
                URI.create(service.getUrl() + "/actions?name=pickUp")).build(), HttpResponse.BodyHandlers.ofString());
        assertThat(r.statusCode()).isEqualTo(200);
        JsonNode pickUp = JSON.readTree(r.body()).get(0);
        assertThat(pickUp.get("primitive").asBoolean()).isTrue();
        assertThat(pickUp.get("source").asText()).isEqualTo("remote:" + RemoteRobot.class.getName());
        assertThat(pickUp.get("signature").asText()).isEqualTo("pickUp(?actor,?object)");
        assertThat(pickUp.get("roles").get(0).get("type").asText()).isEqualTo("io.goalmanager.fol.Symbol");
        assertThat(pickUp.get("conditions").toString())
                .isEqualTo("[{\"kind\":\"PRE\",\"options\":[{\"predicate\":\"on(table,?object)\",\"observability\":\"OBSERVE\"}]}]");
        assertThat(pickUp.get("effects").toString()).contains("{\"type\":\"SUCCESS\",\"predicate\":\"holding(?actor,?object)\"")
                .contains("{\"type\":\"ALWAYS\",\"predicate\":\"touched(?object)\"");

        // the same entries as the component makes in-process, but for the source and the invoker
        for (ActionEntry l : local.getActionDatabase().getEntries()) {
            if (!l.getSource().equals(RemoteRobot.class.getName())) {
                continue;
            }
            ActionEntry e = remote.getActionDatabase().lookup(l.getName(), l.getInputs().size(), "self");
            assertThat(e).as(l.getName()).isNotNull();
            assertThat(e.getInputs()).as(l.getName()).isEqualTo(l.getInputs());
            assertThat(e.getReturns()).as(l.getName()).isEqualTo(l.getReturns());
            assertThat(e.getConditions()).as(l.getName()).isEqualTo(l.getConditions());
            assertThat(e.getEffects()).as(l.getName()).isEqualTo(l.getEffects());
            assertThat(e.getObserves()).as(l.getName()).isEqualTo(l.getObserves());
        }
        assertThat(remote.getRemoteServer().getComponents()).extracting(RemoteServer.AttachedComponent::name)
                .containsExactly(RemoteRobot.class.getName());
    }

    @Test
    void theEditorsActionTreeShowsTheRemoteComponentAndItsActions() {
        try (ActionTreeProbe tree = ActionTreeProbe.follow(remote)) {
            String source = "remote:" + RemoteRobot.class.getName();
            assertThat(tree.groups()).contains("RemoteRobot");
            assertThat(tree.actions(source)).contains("pickUp(?object)", "lookAtTable(?query)", "greet(?name)", "steps(?steps)");
            ActionEntry pickUp = remote.getActionDatabase().getEntries("pickUp").get(0);
            assertThat(tree.isPrimitive(pickUp)).isTrue();
            assertThat(tree.details(pickUp)).contains("pre obs: on(table,?object)", "success: holding(?actor,?object)",
                    "always: touched(?object)");
        }
    }

    @Test
    void theSelectorChoosesARemoteActionForAStateGoal() {
        // no action is named holding: the candidates are those whose effects reach it, pickUp here
        long id = remote.submitGoal("holding(self,plate)");
        assertThat(remote.joinOnGoal(id, 20_000)).isEqualTo(GoalStatus.SUCCEEDED);
        ContextRecord action = remote.getGoal(id).getContextTree().getChildren().stream()
                .filter(c -> c.getKind() == ContextRecord.Kind.ACTION).findFirst().orElseThrow();
        assertThat(action.getText()).isEqualTo("pickUp(self,plate)");
        assertThat(action.getStatus()).isEqualTo(ActionStatus.SUCCESS);
        // the observer (remote too) was asked about the pre-condition
        assertThat(action.getChildren()).extracting(ContextRecord::getText).contains("lookAtTable(on(table,plate))");
    }

    // ------------------------------------------------------------------ the same outcomes as in-process

    /** Every goal runs with the component in-process and remotely; everything the goal did must be the same. */
    @ParameterizedTest
    @ValueSource(strings = {"tidy(self)", "useReturns(self)", "survive(self)", "explode(self,\"jammed\")",
            "refuse(self,FAIL_POSTCONDITIONS)", "refuse(self,FAIL_PRECONDITIONS)", "timeoutTest(self)",
            "pickUp(self,spoon)", "twice(self,notanumber)", "nosuch(self)"})
    void aGoalEndsAsItDoesWithTheComponentInProcess(String goal) {
        Outcome in = run(local, goal);
        Outcome out = run(remote, goal);
        assertThat(out).isEqualTo(in);
    }

    @Test
    void failuresReachTheGoalWithTheirStatusAndCondition() {
        Outcome o = run(remote, "explode(robot3,\"jammed\")");
        assertThat(o.status).isEqualTo(GoalStatus.FAILED);
        assertThat(o.failCondition).isEqualTo("exception(\"java.lang.IllegalStateException\",jammed)");
        assertThat(o.changes).containsExactly("+exploded(robot3)"); // the failure effect
        assertThat(run(remote, "refuse(self,FAIL_POSTCONDITIONS)").actionStatus).isEqualTo(ActionStatus.FAIL_POSTCONDITIONS);
        assertThat(run(remote, "useReturns(robot4)").status).isEqualTo(GoalStatus.SUCCEEDED);
        for (String fact : List.of("doubled(42)", "greeting(\"robot4 greets Ann\")", "found(on(table,cup))")) {
            assertThat(remote.getStateMachine().holds(fact)).as(fact).isTrue();
        }
    }

    @Test
    void aTimeoutReachesTheComponentAsACancel() throws InterruptedException {
        long id = remote.submitGoal("timeoutTest(self)");
        assertThat(remote.joinOnGoal(id, 20_000)).isEqualTo(GoalStatus.SUCCEEDED);
        assertThat(remote.getStateMachine().holds("gaveUp(work)")).isTrue();
        child.awaitOutput("EVENT work interrupted " + id, 1, 10_000);
    }

    @Test
    void aCancelledGoalCancelsTheRemoteCall() throws InterruptedException {
        long id = remote.submitGoal("work(self,30000)");
        child.awaitOutput("EVENT work started " + id, 1, 10_000);
        assertThat(remote.cancelGoal(id)).isTrue();
        assertThat(remote.joinOnGoal(id, 10_000)).isEqualTo(GoalStatus.CANCELED);
        child.awaitOutput("EVENT work interrupted " + id, 1, 10_000);
        assertThat(changes(remote, id)).contains("+interrupted(work)"); // the nonperf effect
    }

    @Test
    void aViolatedOverallConditionCancelsTheRemoteCall() throws InterruptedException {
        remote.getStateMachine().assertFact("powered(robot2)");
        long id = remote.submitGoal("drill(robot2,30000)");
        child.awaitOutput("EVENT work started " + id, 1, 10_000);
        remote.getStateMachine().retractFact("powered(robot2)");
        assertThat(remote.joinOnGoal(id, 10_000)).isEqualTo(GoalStatus.FAILED);
        assertThat(remote.getActionStatus(id)).isEqualTo(ActionStatus.FAIL_OVERALLCONDITIONS);
        assertThat(remote.getGoal(id).getFailCondition()).hasToString("not(powered(robot2))");
        child.awaitOutput("EVENT work interrupted " + id, 1, 10_000);
    }

    @Test
    void aSuspendableCallPausesWhileItsGoalIsSuspended() throws InterruptedException {
        long id = remote.submitGoal("steps(self,15)");
        child.awaitOutput("EVENT step 2", 1, 10_000);
        assertThat(remote.suspendGoal(id)).isTrue();
        awaitStatus(remote, id, GoalStatus.SUSPENDED);
        Thread.sleep(100); // a step under way when the suspension came may still end
        long steps = count("EVENT step ");
        Thread.sleep(400);
        assertThat(count("EVENT step ")).as("no steps while suspended").isEqualTo(steps);
        assertThat(remote.resumeGoal(id)).isTrue();
        assertThat(remote.joinOnGoal(id, 20_000)).isEqualTo(GoalStatus.SUCCEEDED);
        assertThat(count("EVENT step ")).isGreaterThanOrEqualTo(steps + 1);
    }

    @Test
    void aCallThatCannotPauseEndsBeforeItsGoalIsSuspendedAsInProcess() throws InterruptedException {
        for (GoalManagerImpl gm : List.of(local, remote)) {
            long id = gm.submitGoal("work(self,1500)");
            awaitStatus(gm, id, GoalStatus.ACTIVE);
            Thread.sleep(100);
            assertThat(gm.suspendGoal(id)).isTrue();
            Thread.sleep(100);
            assertThat(gm.getGoalStatus(id)).as("still in the primitive").isEqualTo(GoalStatus.ACTIVE);
            awaitStatus(gm, id, GoalStatus.SUSPENDED);
            assertThat(gm.resumeGoal(id)).isTrue();
            assertThat(gm.joinOnGoal(id, 10_000)).isEqualTo(GoalStatus.SUCCEEDED);
        }
    }

    @Test
    void aHundredGoalsInParallelThroughOneRemoteComponentAllEndCorrectly() {
        long[] ids = new long[100];
        for (int i = 0; i < ids.length; i++) {
            ids[i] = remote.submitGoal("echo(self," + (1000 + i) + ")");
        }
        for (int i = 0; i < ids.length; i++) {
            assertThat(remote.joinOnGoal(ids[i], 30_000)).as("goal " + ids[i]).isEqualTo(GoalStatus.SUCCEEDED);
            assertThat(remote.getStateMachine().holds("echoed(" + (1000 + i) + ")")).isTrue();
        }
        // and 20 slow ones with 20 quick ones among them, the slow ones cancelled half-way
        long[] slow = new long[20];
        for (int i = 0; i < slow.length; i++) {
            slow[i] = remote.submitGoal("work(self,30000)");
        }
        for (int i = 0; i < 20; i++) {
            assertThat(remote.joinOnGoal(remote.submitGoal("twice(self," + i + ")"), 10_000)).isEqualTo(GoalStatus.SUCCEEDED);
        }
        for (long id : slow) {
            remote.cancelGoal(id);
        }
        for (long id : slow) {
            assertThat(remote.joinOnGoal(id, 10_000)).isEqualTo(GoalStatus.CANCELED);
        }
        assertThat(remote.getRemoteServer().getComponents().get(0).callsInFlight()).isZero();
    }

    // ------------------------------------------------------------------ helpers

    /** Everything a goal did that the test can compare across processes. */
    record Outcome(GoalStatus status, ActionStatus actionStatus, String failCondition, List<String> changes, List<String> tree) {
    }

    private static Outcome run(GoalManagerImpl gm, String goal) {
        long id = gm.submitGoal(goal);
        GoalStatus s = gm.joinOnGoal(id, 20_000);
        Goal g = gm.getGoal(id);
        List<String> tree = new ArrayList<>();
        describe(g.getContextTree(), "", tree);
        return new Outcome(s, g.getActionStatus(), g.getFailCondition() == null ? null : g.getFailCondition().toString(),
                changes(gm, id), tree);
    }

    private static List<String> changes(GoalManagerImpl gm, long id) {
        List<String> out = new ArrayList<>();
        for (StateChange c : gm.getStateMachine().getHistory(id)) {
            out.add((c.getKind() == StateChange.Kind.ASSERT ? "+" : "-") + c.getFact());
        }
        return out;
    }

    /** The context tree without times: what ran, nested, with statuses and conditions. */
    private static void describe(ContextRecord r, String indent, List<String> out) {
        if (r.getKind() != ContextRecord.Kind.GOAL) {
            out.add(indent + r.getKind() + " " + r.getText() + " " + r.getStatus()
                    + (r.getFailCondition() == null ? "" : " " + r.getFailCondition()));
        }
        for (ContextRecord c : r.getChildren()) {
            describe(c, indent + "  ", out);
        }
    }

    private static void awaitStatus(GoalManagerImpl gm, long id, GoalStatus s) throws InterruptedException {
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(10);
        while (gm.getGoalStatus(id) != s) {
            assertThat(System.nanoTime()).as("goal " + id + " " + s + ", is " + gm.getGoalStatus(id)).isLessThan(deadline);
            Thread.sleep(5);
        }
    }

    private static long count(String text) {
        return child.output().stream().filter(l -> l.contains(text)).count();
    }
}
