package io.goalmanager;

import io.goalmanager.editor.GoalManagerEditor;
import io.goalmanager.planner.Planners;
import org.junit.jupiter.api.Test;

import java.io.File;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.stream.Collectors;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * The optional dependencies of the library (the planner's PDDL4J, the editor's RSyntaxTextArea):
 * without them the rest works, and each feature fails with a message that names what to add. Run
 * in a child JVM whose class path is this one's without those jars.
 */
class OptionalDependenciesTest {
    @Test
    void withoutPddl4jAndRSyntaxTextAreaGoalsRunAndTheFeaturesSayWhatIsMissing() throws Exception {
        List<String> entries = Arrays.asList(System.getProperty("java.class.path").split(File.pathSeparator));
        List<String> reduced = entries.stream()
                .filter(e -> !e.contains("pddl4j") && !e.contains("rsyntaxtextarea"))
                .collect(Collectors.toList());
        assertThat(reduced).hasSize(entries.size() - 2);
        Path out = Files.createTempFile("optional-deps", ".txt");
        try {
            Process p = new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                    "-XX:+UseSerialGC", "-XX:TieredStopAtLevel=1", "-Djava.awt.headless=true",
                    "-cp", String.join(File.pathSeparator, reduced), OptionalDependenciesProbe.class.getName())
                    .redirectErrorStream(true).redirectOutput(out.toFile()).start();
            if (!p.waitFor(90, TimeUnit.SECONDS)) {
                p.destroyForcibly();
                throw new AssertionError("the probe did not end within 90 s:\n" + Files.readString(out));
            }
            String text = Files.readString(out, StandardCharsets.UTF_8);
            assertThat(p.exitValue()).as(text).isZero();
            assertThat(text).as(text)
                    .contains("absent: fr.uga.pddl4j.planners.statespace.hsp.HSP\n")
                    .contains("absent: org.fife.ui.rsyntaxtextarea.RSyntaxTextArea\n")
                    .contains("plain goal: SUCCEEDED\n")
                    .contains("planned goal: FAILED\n")
                    .contains(": FAILED (" + Planners.PDDL4J_MISSING + ")")
                    .contains("editor: " + GoalManagerEditor.RSYNTAXTEXTAREA_MISSING + "\n")
                    .doesNotContain("NoClassDefFoundError")
                    .doesNotContain("Exception");
        } finally {
            Files.deleteIfExists(out);
        }
    }
}
