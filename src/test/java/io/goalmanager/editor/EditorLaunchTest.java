package io.goalmanager.editor;

import io.goalmanager.cli.Main;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import javax.swing.SwingUtilities;
import java.awt.Frame;
import java.awt.GraphicsEnvironment;
import java.awt.event.WindowEvent;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeFalse;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

/** {@code goal-manager -editor}: the command line opens the window and ends when it closes. */
class EditorLaunchTest {
    @TempDir
    Path dir;

    @Test
    void withoutADisplayTheEditorFlagIsAnError() throws Exception {
        assumeTrue(GraphicsEnvironment.isHeadless(), "a display is there");
        Path f = dir.resolve("a.asl");
        Files.writeString(f, "() = a() {\n}\n");
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        PrintStream err = System.err;
        ByteArrayOutputStream errBytes = new ByteArrayOutputStream();
        System.setErr(new PrintStream(errBytes, true, StandardCharsets.UTF_8));
        try {
            int code = Main.run(new String[] {"-editor", "-dbfile", f.toString()}, new PrintStream(out), System.err);
            assertThat(code).isEqualTo(2);
        } finally {
            System.setErr(err);
        }
        assertThat(errBytes.toString(StandardCharsets.UTF_8)).contains("-editor needs a display");
    }

    @Test
    void theWindowOpensOnScriptsWithErrorsAndClosingItEndsTheRun() throws Exception {
        assumeFalse(GraphicsEnvironment.isHeadless(), "no display: run under Xvfb");
        Path good = dir.resolve("good.asl");
        Path bad = dir.resolve("bad.asl");
        Files.writeString(good, "() = hello() {\n    op:log(\"info\", \"hello\");\n}\n");
        Files.writeString(bad, "() = broken() {\n    op:log(\"info\", \"x\"\n}\n");
        ByteArrayOutputStream errBytes = new ByteArrayOutputStream();
        PrintStream err = new PrintStream(errBytes, true, StandardCharsets.UTF_8);
        CompletableFuture<Integer> run = CompletableFuture.supplyAsync(() -> Main.run(
                new String[] {"-editor", "-dbfile", dir.toString()}, new PrintStream(new ByteArrayOutputStream()), err));
        Frame editor = null;
        long end = System.currentTimeMillis() + 15_000;
        while (editor == null && System.currentTimeMillis() < end) {
            for (Frame f : Frame.getFrames()) {
                if (f instanceof EditorWindow && f.isShowing() && !((EditorWindow) f).workspace().roots().isEmpty()
                        && ((EditorWindow) f).workspace().roots().get(0).equals(dir)) {
                    editor = f;
                }
            }
            Thread.sleep(50);
        }
        assertThat(editor).as("the editor window").isNotNull();
        EditorWindow w = (EditorWindow) editor;
        // the broken file did not stop the start; the good one is loaded
        assertThat(GoalManagerEditor.onEdt(() -> w.workspace().isLoaded(good))).isTrue();
        assertThat(GoalManagerEditor.onEdt(() -> w.workspace().lastResult(bad).ok())).isFalse();
        assertThat(errBytes.toString(StandardCharsets.UTF_8)).contains(bad + ":"); // its errors are printed
        assertThat(run).isNotDone();
        SwingUtilities.invokeAndWait(() -> w.dispatchEvent(new WindowEvent(w, WindowEvent.WINDOW_CLOSING)));
        assertThat(run.get(10, TimeUnit.SECONDS)).isZero();
    }
}
