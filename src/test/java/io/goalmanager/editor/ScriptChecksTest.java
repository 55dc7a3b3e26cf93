package io.goalmanager.editor;

import io.goalmanager.asl.AslLoader;
import io.goalmanager.asl.AslProblem;
import org.junit.jupiter.api.Test;

import java.util.List;
import java.util.Set;

import static org.assertj.core.api.Assertions.assertThat;

class ScriptChecksTest {
    private final ScriptChecks checks = new ScriptChecks(new AslLoader(), Set.of("grasp")::contains);

    @Test
    void cleanTextHasNoMarkers() {
        assertThat(checks.check("() = wave() {\n    op:log(\"info\", \"hi\");\n}\n", "wave.asl")).isEmpty();
    }

    @Test
    void aSyntaxErrorIsPlacedAtItsLineAndColumn() {
        String text = "() = wave() {\n    op:log(\"info\", \"hi\")\n    act:grasp(mug);\n}\n";
        List<ProblemMarker> m = checks.check(text, "wave.asl");
        assertThat(m).isNotEmpty();
        ProblemMarker first = m.get(0);
        assertThat(first.isError()).isTrue();
        // the loader reports the missing ';' right after the token before it (line 2) or at the next token (line 3)
        assertThat(first.line()).isIn(2, 3);
        TextPositions pos = new TextPositions(text);
        assertThat(first.offset()).isBetween(pos.lineStart(2), pos.lineEnd(3));
        assertThat(first.length()).isGreaterThanOrEqualTo(1);
        assertThat(first.offset() + first.length()).isLessThanOrEqualTo(text.length());
    }

    @Test
    void markerOffsetsFollowTheLoadersColumns() {
        String text = "() = a() {\n  op:log(\"info\", ?undefinedRole);\n}\n";
        AslLoader loader = new AslLoader();
        List<AslProblem> problems = loader.load(text, "a.asl").problems();
        assertThat(problems).isNotEmpty();
        List<ProblemMarker> m = ScriptChecks.markers(text, problems);
        for (int i = 0; i < m.size(); i++) {
            AslProblem p = problems.get(i);
            ProblemMarker k = m.get(i);
            assertThat(k.line()).isEqualTo(p.line());
            assertThat(k.column()).isEqualTo(p.column());
            assertThat(k.offset()).isEqualTo(new TextPositions(text).offset(p.line(), p.column()));
        }
        // the marker underlines the variable the loader complains about
        ProblemMarker var = m.stream().filter(k -> text.startsWith("?undefinedRole", k.offset())).findFirst().orElseThrow();
        assertThat(var.length()).isEqualTo("?undefinedRole".length());
    }

    @Test
    void unknownActionsAreWarningsKnownOnesAreNot() {
        String text = "() = a() {\n  act:grasp(mug);\n  act:teleport(mars);\n  act:b();\n}\n() = b() {\n}\n";
        List<ProblemMarker> m = checks.check(text, "a.asl");
        assertThat(m).hasSize(1);
        assertThat(m.get(0).isError()).isFalse();
        assertThat(m.get(0).line()).isEqualTo(3);
        assertThat(m.get(0).message()).contains("teleport");
    }

    @Test
    void anErrorAtTheEndOfTheTextStaysInside() {
        String text = "() = a() {\n  op:log(\"info\", \"x\");\n";
        List<ProblemMarker> m = checks.check(text, "a.asl");
        assertThat(m).isNotEmpty();
        for (ProblemMarker k : m) {
            assertThat(k.offset()).isBetween(0, text.length());
            assertThat(k.offset() + k.length()).isLessThanOrEqualTo(text.length());
        }
    }

    @Test
    void textPositionsCountCodePoints() {
        String text = "a\n\uD83D\uDE00b\nc";
        TextPositions p = new TextPositions(text);
        assertThat(p.lineCount()).isEqualTo(3);
        assertThat(p.offset(2, 2)).isEqualTo(4); // after the emoji (two chars)
        assertThat(p.offset(2, 99)).isEqualTo(p.lineEnd(2));
        assertThat(p.lineOf(4)).isEqualTo(2);
        assertThat(p.lineOf(6)).isEqualTo(3);
    }
}
