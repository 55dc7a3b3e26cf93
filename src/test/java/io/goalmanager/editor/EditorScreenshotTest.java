package io.goalmanager.editor;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.db.ScriptEntry;
import io.goalmanager.goal.GoalStatus;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import javax.imageio.ImageIO;
import javax.swing.JFrame;
import javax.swing.tree.DefaultMutableTreeNode;
import javax.swing.tree.TreePath;
import java.awt.Graphics2D;
import java.awt.GraphicsEnvironment;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeFalse;

/**
 * Renders the editor with the robot scripts loaded and a goal run, as the pictures of
 * {@code docs/editor.md}: {@code editor.png} (the goal viewer), {@code editor-script.png}
 * (the script editor with a problem) and {@code editor-beliefs.png} (a query and the history). They go to {@code target/} unless the system property
 * {@code editor.screenshots} names another folder ({@code -Deditor.screenshots=docs}).
 */
class EditorScreenshotTest {
    @TempDir
    Path dir;

    @Test
    void screenshots() throws Exception {
        assumeFalse(GraphicsEnvironment.isHeadless(), "no display: screenshots are taken under Xvfb");
        Path out = Path.of(System.getProperty("editor.screenshots", "target"));
        Files.createDirectories(out);
        // the script paths shown in the window read as in a checkout: scripts/robot/...
        Path scripts = dir.resolve("scripts");
        try (GoalManagerImpl gm = Fixtures.robot(scripts)) {
            EditorWindow w = GoalManagerEditor.onEdt(() -> {
                EditorWindow x = new EditorWindow(gm, new ScriptedDialogs(), () -> { });
                x.setSize(1440, 900);
                x.setLocation(0, 0);
                x.setVisible(true);
                return x;
            });
            try {
                GoalManagerEditor.onEdt(() -> {
                    ScriptEntry drive = (ScriptEntry) gm.getActionDatabase().getEntries("driveTo").get(0);
                    w.actions().reveal(drive);
                    DefaultMutableTreeNode n = w.actions().model().nodeOf(drive);
                    for (int i = 0; i < n.getChildCount(); i++) {
                        w.actions().tree().expandPath(new TreePath(((DefaultMutableTreeNode) n.getChildAt(i)).getPath()));
                    }
                    w.commands().openEntry(gm.getActionDatabase().getEntries("tidyUp").get(0));
                    w.commands().openEntry(drive);
                    w.mainTabs().setSelectedIndex(1);
                    w.goals().goalField().setText("tidyUp(self)");
                    w.goals().submit();
                    return null;
                });
                long id = gm.getGoals().get(0).id();
                assertThat(gm.joinOnGoal(id, 30_000)).isEqualTo(GoalStatus.SUCCEEDED);
                // one more that succeeds, one whose preconditions do not hold
                for (String goal : new String[] {"at(self,garden)", "fetch(self,vase,garden)"}) {
                    GoalManagerEditor.onEdt(() -> {
                        w.goals().goalField().setText(goal);
                        w.goals().submit();
                        return null;
                    });
                    gm.joinOnGoal(gm.getGoals().get(gm.getGoals().size() - 1).id(), 30_000);
                }
                GoalManagerEditor.onEdt(() -> {
                    w.goals().select(id);
                    return null;
                });
                Thread.sleep(800); // the viewer's refresh timer and the log catch up
                snap(w, out.resolve("editor.png"));

                GoalManagerEditor.onEdt(() -> {
                    w.mainTabs().setSelectedIndex(0);
                    ScriptTab t = w.editor().current();
                    // a mistyped operator (a warning) and a missing ';' (an error)
                    int at = t.text().indexOf("op:sleep(150);");
                    t.textArea().replaceRange("op:slep(150)", at, at + "op:sleep(150);".length());
                    t.checkNow();
                    t.textArea().setCaretPosition(at + "op:slep(150)".length());
                    return null;
                });
                Thread.sleep(500);
                snap(w, out.resolve("editor-script.png"));

                GoalManagerEditor.onEdt(() -> {
                    w.mainTabs().setSelectedIndex(2);
                    w.beliefs().queryField().setText("located(What,Where)");
                    w.beliefs().runQuery("located(What,Where)");
                    return null;
                });
                Thread.sleep(500);
                snap(w, out.resolve("editor-beliefs.png"));
            } finally {
                GoalManagerEditor.onEdt(() -> {
                    w.closeNow();
                    return null;
                });
            }
        }
        assertThat(out.resolve("editor.png")).exists();
    }

    private static void snap(JFrame w, Path file) {
        BufferedImage img = GoalManagerEditor.onEdt(() -> {
            BufferedImage b = new BufferedImage(w.getRootPane().getWidth(), w.getRootPane().getHeight(),
                    BufferedImage.TYPE_INT_RGB);
            Graphics2D g = b.createGraphics();
            w.getRootPane().paint(g);
            g.dispose();
            return b;
        });
        try {
            ImageIO.write(img, "png", file.toFile());
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
