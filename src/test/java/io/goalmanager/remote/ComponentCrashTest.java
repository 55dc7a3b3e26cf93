package io.goalmanager.remote;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import io.goalmanager.GoalManagerImpl;
import io.goalmanager.action.ActionStatus;
import io.goalmanager.editor.ActionTreeProbe;
import io.goalmanager.goal.GoalStatus;
import io.goalmanager.service.AgentService;
import io.goalmanager.service.ServiceConfig;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * The component's process is killed (SIGKILL, no goodbye) in the middle of a call: that goal
 * fails naming the component, its actions leave the database (and {@code GET /actions}), a goal
 * that needs them afterwards gets FAIL_NOTFOUND; a new process of the component brings them back
 * while the Goal Manager keeps running.
 */
class ComponentCrashTest {
    private static final ObjectMapper JSON = new ObjectMapper();

    @TempDir
    Path dir;

    @Test
    void killingTheComponentMidCallFailsThatGoalAndRestartingItBringsItsActionsBack() throws Exception {
        try (GoalManagerImpl gm = GoalManagerImpl.builder().grpcPort(0).planner("none").build();
             AgentService api = AgentService.start(gm, ServiceConfig.builder().port(0).accessLog(false).build())) {
            String target = "localhost:" + gm.getRemoteServer().getPort();
            ActionTreeProbe tree = ActionTreeProbe.follow(gm);
            String source = "remote:" + RemoteRobot.class.getName();
            HttpClient http = HttpClient.newHttpClient();
            ComponentProcess first = ComponentProcess.start(dir, target, RemoteRobot.class.getName());
            try {
                first.awaitAttached(1, 60_000);
                assertThat(actionNames(http, api)).contains("pickUp", "work", "echo");
                assertThat(tree.actions(source)).contains("pickUp(?object)", "work(?millis)");

                long busy = gm.submitGoal("work(self,60000)");
                first.awaitOutput("EVENT work started " + busy, 1, 20_000);
                first.kill();

                assertThat(gm.joinOnGoal(busy, 20_000)).isEqualTo(GoalStatus.FAILED);
                assertThat(gm.getActionStatus(busy)).isEqualTo(ActionStatus.FAIL);
                assertThat(gm.getGoal(busy).getFailCondition())
                        .hasToString("componentLost(\"" + RemoteRobot.class.getName() + "\")");
                assertThat(actionNames(http, api)).doesNotContain("pickUp", "work", "echo");
                assertThat(tree.groups()).doesNotContain("RemoteRobot"); // the editor's tree follows
                assertThat(gm.getRemoteServer().getComponents()).isEmpty();

                long later = gm.submitGoal("work(self,10)");
                assertThat(gm.joinOnGoal(later, 10_000)).isEqualTo(GoalStatus.FAILED);
                assertThat(gm.getActionStatus(later)).isEqualTo(ActionStatus.FAIL_NOTFOUND);
            } finally {
                first.kill();
            }

            try (ComponentProcess second = ComponentProcess.start(dir, target, RemoteRobot.class.getName())) {
                second.awaitAttached(1, 60_000);
                assertThat(actionNames(http, api)).contains("pickUp", "work", "echo");
                assertThat(tree.actions(source)).contains("pickUp(?object)", "work(?millis)");
                long again = gm.submitGoal("work(self,10)");
                assertThat(gm.joinOnGoal(again, 20_000)).isEqualTo(GoalStatus.SUCCEEDED);
                second.awaitOutput("EVENT work finished " + again, 1, 10_000);
            }
        }
    }

    private static List<String> actionNames(HttpClient http, AgentService api) throws Exception {
        HttpResponse<String> r = http.send(HttpRequest.newBuilder(URI.create(api.getUrl() + "/actions")).build(),
                HttpResponse.BodyHandlers.ofString());
        assertThat(r.statusCode()).isEqualTo(200);
        List<String> names = new ArrayList<>();
        for (JsonNode a : JSON.readTree(r.body())) {
            names.add(a.get("name").asText());
        }
        return names;
    }
}
