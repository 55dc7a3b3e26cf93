package io.goalmanager.editor;

import io.goalmanager.asl.AslLoader;
import io.goalmanager.asl.LoadResult;
import io.goalmanager.asl.ast.ActionDefinition;
import io.goalmanager.asl.ast.Pos;
import org.junit.jupiter.api.Test;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

class ScriptTextTest {
    private static final String TEXT = ""
            + "// Two actions.\n"
            + "\n"
            + "// first says hello\n"
            + "() = first() {\n"
            + "    op:log(\"info\", \"a } in a string { and ?x\");\n"
            + "    /* a } in a comment */\n"
            + "    if (true) { op:log(\"info\", \"nested\"); }\n"
            + "}\n"
            + "\n"
            + "/** second\n"
            + "    in a block comment */\n"
            + "() = second(Symbol ?x) {\n"
            + "    op:log(\"info\", \"?x\");\n"
            + "}\n";

    private static ActionDefinition def(String text, String name) {
        LoadResult r = new AslLoader().load(text, "t.asl");
        assertThat(r.ok()).as(r.problems().toString()).isTrue();
        return r.definitions().stream().filter(d -> d.name().equals(name)).findFirst().orElseThrow();
    }

    @Test
    void aDefinitionsRangeCoversItsCommentsAndBracesInStringsDoNotCount() {
        ScriptText.Range r = ScriptText.definitionRange(TEXT, def(TEXT, "first").pos());
        assertThat(TEXT.substring(r.start(), r.end())).startsWith("// first says hello\n() = first() {")
                .endsWith("nested\"); }\n}\n");
        ScriptText.Range r2 = ScriptText.definitionRange(TEXT, def(TEXT, "second").pos());
        assertThat(TEXT.substring(r2.start(), r2.end())).startsWith("/** second\n").endsWith("}\n");
        assertThat(r2.end()).isEqualTo(TEXT.length());
    }

    @Test
    void removingOneKeepsTheOtherAndTheHeader() {
        ScriptText.Edit e = ScriptText.remove(TEXT, def(TEXT, "first").pos());
        assertThat(e.text()).startsWith("// Two actions.\n\n/** second").doesNotContain("first");
        LoadResult r = new AslLoader().load(e.text(), "t.asl");
        assertThat(r.ok()).isTrue();
        assertThat(r.definitions()).extracting(ActionDefinition::name).containsExactly("second");

        ScriptText.Edit e2 = ScriptText.remove(TEXT, def(TEXT, "second").pos());
        assertThat(e2.text()).endsWith("nested\"); }\n}\n\n").doesNotContain("second");
        assertThat(new AslLoader().load(e2.text(), "t.asl").definitions()).extracting(ActionDefinition::name)
                .containsExactly("first");
    }

    @Test
    void insertingAfterADefinition() {
        String block = "() = third() {\n}\n";
        ScriptText.Edit e = ScriptText.insertAfter(TEXT, def(TEXT, "first").pos(), block);
        assertThat(e.text().substring(e.offset())).startsWith(block + "\n/** second");
        assertThat(new AslLoader().load(e.text(), "t.asl").definitions()).extracting(ActionDefinition::name)
                .containsExactly("first", "third", "second");
        ScriptText.Edit last = ScriptText.insertAfter(TEXT, def(TEXT, "second").pos(), block);
        assertThat(last.text()).endsWith("}\n\n" + block);
    }

    @Test
    void appendingAtTheEnd() {
        assertThat(ScriptText.append("", "x\n").text()).isEqualTo("x\n");
        assertThat(ScriptText.append("a\n", "x\n").text()).isEqualTo("a\n\nx\n");
        assertThat(ScriptText.append("a", "x").text()).isEqualTo("a\n\nx\n");
        ScriptText.Edit e = ScriptText.append("a\n\n", "x\n");
        assertThat(e.text()).isEqualTo("a\n\nx\n");
        assertThat(e.offset()).isEqualTo(3);
    }

    @Test
    void noDefinitionAtAPosition() {
        assertThatThrownBy(() -> ScriptText.definitionRange(TEXT, new Pos(5, 5)))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("5:5");
    }
}
