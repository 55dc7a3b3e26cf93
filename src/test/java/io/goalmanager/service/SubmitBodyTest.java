package io.goalmanager.service;

import org.junit.jupiter.api.Test;

import java.nio.charset.StandardCharsets;

import static org.assertj.core.api.Assertions.assertThat;

/** The submit body's common shape is read without a tree; everything else is left to the tree (and its 400s). */
class SubmitBodyTest {
    private static SubmitBody parse(String body) {
        return SubmitBody.parse(body.getBytes(StandardCharsets.UTF_8));
    }

    @Test
    void readsTheGoalAndTheTypeInEitherOrderWithWhiteSpace() {
        SubmitBody b = parse("{\"goal\":\"at(self,kitchen)\",\"type\":\"ACT\"}");
        assertThat(b.goal).isEqualTo("at(self,kitchen)");
        assertThat(b.type).isEqualTo("ACT");
        b = parse(" \r\n{ \"type\" : \"simulate\" ,\t\"goal\" : \"say(self, 'hi there')\" }\n");
        assertThat(b.goal).isEqualTo("say(self, 'hi there')");
        assertThat(b.type).isEqualTo("simulate");
        b = parse("{\"goal\":\"\"}");
        assertThat(b.goal).isEmpty();
        assertThat(b.type).isNull();
    }

    @Test
    void leavesAnythingUnusualToTheTree() {
        String[] unusual = {
                "", " ", "[]", "\"goal\"", "{}", "{\"type\":\"ACT\"}", "{\"goal\":\"a\",\"goal\":\"b\"}",
                "{\"goal\":\"a\",\"type\":\"ACT\",\"type\":\"ACT\"}", "{\"goal\":\"a\",\"extra\":1}",
                "{\"goal\":\"a\",\"type\":null}", "{\"goal\":7}", "{\"goal\":\"say(self,\\\"x\\\")\"}",
                "{\"goal\":\"h\u00e9\"}", "{\"goal\":\"a\tb\"}", "{\"goal\":\"a\"", "{\"goal\":\"a\",}", "{\"goal\":\"a\"} x",
                "{\"goal\":\"a\"}}", "{\"goal\" \"a\"}", "{\"goal\":\"a\" \"type\":\"ACT\"}", "{\"goa\":\"a\"}", "{goal:\"a\"}",
                "{\"goal\":\"a"
        };
        for (String body : unusual) {
            assertThat(parse(body)).as(body).isNull();
        }
    }
}
