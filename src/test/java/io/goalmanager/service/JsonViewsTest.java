package io.goalmanager.service;

import com.fasterxml.jackson.databind.ObjectMapper;
import io.goalmanager.action.ActionStatus;
import io.goalmanager.goal.ExecutionType;
import io.goalmanager.goal.GoalInfo;
import io.goalmanager.goal.GoalStatus;
import org.junit.jupiter.api.Test;

import java.nio.charset.StandardCharsets;
import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;

/** The goal object written straight to bytes (the hot path) is the one the tree form gives, byte for byte. */
class JsonViewsTest {
    private final ObjectMapper json = new ObjectMapper();
    private final JsonViews views = new JsonViews(json);

    @Test
    void goalBytesAreTheTreeFormByteForByte() throws Exception {
        List<GoalInfo> goals = List.of(
                new GoalInfo(7, "at(self,kitchen)", "self", ExecutionType.ACT, GoalStatus.PENDING, ActionStatus.INITIALIZED,
                        null, 1797154394659L, 0, 0),
                new GoalInfo(8, "say(self,\"h\u00e9 \\\"x\\\"\n\")", "robot\u20ac", ExecutionType.SIMULATE, GoalStatus.FAILED,
                        ActionStatus.FAIL_PRECONDITIONS, "not(free(door))", 1, 2, 3),
                new GoalInfo(Long.MAX_VALUE, "on(a,b)", "self", ExecutionType.ACT, GoalStatus.SUCCEEDED, ActionStatus.SUCCESS,
                        null, 10, 11, 12, List.of("unstack(self,c,a)", "putDown(self,c)")),
                new GoalInfo(9, "on(a,b)", null, ExecutionType.ACT, GoalStatus.FAILED, ActionStatus.FAIL_PRECONDITIONS,
                        "not(name(a,\"b\"))", 10, 0, 12, List.of("say(self,\"\u00e9\")")),
                new GoalInfo(10, "on(a,b)", "self", ExecutionType.ACT, GoalStatus.ACTIVE, ActionStatus.PROGRESS,
                        null, 10, 11, 0, List.of("say(self,'tab\there')")),
                // numbers at the digit counts' edges (written digit by digit)
                new GoalInfo(0, "step()", "self", ExecutionType.ACT, GoalStatus.SUCCEEDED, ActionStatus.SUCCESS,
                        null, 9, 99, 100, List.of()),
                new GoalInfo(1_000_000, "step()", "self", ExecutionType.ACT, GoalStatus.SUCCEEDED, ActionStatus.SUCCESS,
                        null, 999_999, 1_000_000_000_000_000_000L, Long.MAX_VALUE - 1),
                // times in one millisecond (copied from the first), and an odd and an even digit count
                new GoalInfo(11, "step()", "self", ExecutionType.ACT, GoalStatus.SUCCEEDED, ActionStatus.SUCCESS,
                        null, 1797154394659L, 1797154394659L, 1797154394659L, List.of()),
                new GoalInfo(12, "step()", "self", ExecutionType.ACT, GoalStatus.SUCCEEDED, ActionStatus.SUCCESS,
                        null, 1797154394659L, 1797154394659L, 1797154394660L, List.of()),
                new GoalInfo(123_456, "step()", "self", ExecutionType.ACT, GoalStatus.ACTIVE, ActionStatus.PROGRESS,
                        null, 10, 10, 0, List.of()));
        for (GoalInfo g : goals) {
            String tree = json.writeValueAsString(views.goal(g));
            assertThat(new String(views.goalBytes(g), StandardCharsets.UTF_8)).isEqualTo(tree);
        }
    }

    @Test
    void submittedIsIdAndStatus() throws Exception {
        assertThat(json.readTree(views.submitted(42, GoalStatus.PENDING)))
                .isEqualTo(json.createObjectNode().put("id", 42).put("status", "PENDING"));
        for (long id : new long[] {0, 9, 10, 99, 100, 123_456_789, Long.MAX_VALUE}) {
            assertThat(new String(views.submitted(id, GoalStatus.ACTIVE), StandardCharsets.US_ASCII))
                    .isEqualTo(json.writeValueAsString(json.createObjectNode().put("id", id).put("status", "ACTIVE")));
        }
    }
}
