package io.goalmanager.editor;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.db.ActionEntry;
import io.goalmanager.db.ScriptEntry;
import io.goalmanager.execution.ContextRecord;
import io.goalmanager.goal.GoalInfo;
import io.goalmanager.goal.GoalStatus;
import org.fife.ui.rsyntaxtextarea.parser.ParserNotice;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import javax.swing.JTree;
import javax.swing.SwingUtilities;
import javax.swing.tree.DefaultMutableTreeNode;
import javax.swing.tree.TreePath;
import java.awt.Component;
import java.awt.GraphicsEnvironment;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.event.WindowEvent;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.function.BooleanSupplier;
import java.util.function.Supplier;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeFalse;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

/**
 * The editor in a real window, driven by mouse and keyboard through {@link Robot} and by direct
 * component access on the event dispatch thread. Skipped without a display (run under Xvfb).
 */
class EditorWindowTest {
    @TempDir
    Path dir;
    private GoalManagerImpl gm;
    private EditorWindow window;
    private ScriptedDialogs dialogs;
    private CountDownLatch closed;
    private Robot robot;

    @BeforeEach
    void open() throws Exception {
        assumeFalse(GraphicsEnvironment.isHeadless(), "no display: the window tests run under Xvfb (DISPLAY=:99)");
        gm = Fixtures.robot(dir);
        dialogs = new ScriptedDialogs();
        closed = new CountDownLatch(1);
        window = edt(() -> {
            // left where the window puts itself (see EditorWindow: no moves once it has an X peer)
            EditorWindow w = new EditorWindow(gm, dialogs, closed::countDown);
            w.setVisible(true);
            w.toFront();
            return w;
        });
        robot = new Robot();
        robot.setAutoDelay(15);
        robot.waitForIdle();
        await("the window shows", () -> window.isShowing());
        robot.delay(200); // the split panes take their proportions once shown
        robot.waitForIdle();
    }

    @AfterEach
    void close() {
        if (window != null) {
            edt(() -> {
                window.closeNow();
                return null;
            });
            // the X server takes the window away a moment later; the next test's clicks must not go to it
            if (robot != null) {
                robot.waitForIdle();
                robot.delay(300);
            }
        }
        if (gm != null) {
            gm.close();
        }
    }

    // ------------------------------------------------------------------ the tests

    @Test
    void loadAFileEditItSeeTheErrorFixItSaveAndReadItBack() throws Exception {
        Path root = dir.resolve("robot");
        Path file = root.resolve("gestures.asl");
        String original = "// Gestures.\n() = wave(Symbol ?who) {\n    op:log(\"info\", \"waving at ?who\");\n"
                + "    op:log(\"info\", \"waved\");\n}\n";
        Files.writeString(file, original);
        edt(() -> {
            window.files().refresh();
            return null;
        });
        assertThat(gm.getActionDatabase().hasName("wave")).isFalse();

        // double-click the file in the script tree: it opens and loads
        doubleClick(window.files().tree(), edt(() -> new TreePath(window.files().model().nodeOf(file).getPath())));
        await("the file opens in a tab", () -> window.editor().current() != null
                && file.equals(window.editor().current().file()));
        await("its action is in the database", () -> gm.getActionDatabase().hasName("wave"));
        await("and in the Action Database tree", () -> window.actions().model().groupOf(file.toString()) != null);
        ScriptTab tab = edt(() -> window.editor().current());
        await("the file checks clean", () -> tab.problems().isEmpty());

        // delete the ';' of line 3 with the keyboard (not one right before a '}': that one is repaired)
        int semicolon = original.indexOf("?who\");") + 6;
        clickInto(tab.textArea());
        edt(() -> {
            tab.textArea().setCaretPosition(semicolon + 1);
            return null;
        });
        key(KeyEvent.VK_BACK_SPACE);
        await("the ';' is gone", () -> !tab.text().contains("?who\");"));
        await("an error marker appears while typing", () -> tab.problems().stream().anyMatch(ProblemMarker::isError));
        ProblemMarker m = edt(() -> tab.problems().get(0));
        assertThat(m.line()).isBetween(3, 4);
        assertThat(edt(() -> tab.textArea().getParserNotices()))
                .anySatisfy(n -> {
                    // the squiggle: an error notice underlining the marker's place
                    assertThat(n.getLevel()).isEqualTo(ParserNotice.Level.ERROR);
                    assertThat(n.getOffset()).isEqualTo(m.offset());
                    assertThat(n.getLength()).isGreaterThan(0);
                });
        assertThat(edt(() -> window.editor().problemTable().getRowCount())).isGreaterThan(0);
        assertThat(edt(() -> tab.isDirty())).isTrue();

        // type it back: the marker goes
        key(KeyEvent.VK_SEMICOLON);
        await("the ';' is back", () -> tab.text().contains("?who\");"));
        await("the marker goes", () -> tab.problems().isEmpty() && tab.textArea().getParserNotices().isEmpty());

        // one more step, then Ctrl+S saves and reloads
        edt(() -> {
            tab.textArea().insert("    op:log(\"info\", \"done\");\n", tab.text().lastIndexOf("}"));
            return null;
        });
        keyWith(InputEvent.CTRL_DOWN_MASK, KeyEvent.VK_S);
        await("saved", () -> !tab.isDirty());
        String saved = Files.readString(file);
        assertThat(saved).isEqualTo(edt(tab::text)).startsWith("// Gestures.\n").contains("\"done\");\n}");
        ScriptEntry wave = (ScriptEntry) gm.getActionDatabase().getEntries("wave").get(0);
        assertThat(wave.getDefinition().body().statements()).hasSize(3);
        assertThat(edt(window::statusText)).contains("1 action loaded");
    }

    @Test
    void submitAGoalAndSeeItSucceed() throws Exception {
        edt(() -> {
            window.mainTabs().setSelectedIndex(1);
            window.goals().goalField().setText("tidyUp(self)");
            return null;
        });
        robot.waitForIdle();
        click(edt(() -> find(window.goals(), "submitGoal")));
        await("the goal is in the table", () -> window.goals().goals().getRowCount() == 1);
        GoalInfo g = edt(() -> window.goals().goals().goalAt(0));
        assertThat(g.goal()).isEqualTo("tidyUp(self)");
        awaitLong("the goal succeeds", () -> window.goals().goals().goalAt(0).status() == GoalStatus.SUCCEEDED, 30_000);
        assertThat(gm.getGoalStatus(g.id())).isEqualTo(GoalStatus.SUCCEEDED);
        assertThat(edt(() -> window.goals().table().getSelectedRow())).isEqualTo(0);
        // the context tree of the selected goal shows its steps and their statuses
        await("the context tree shows the steps", () -> {
            Object root = window.goals().contextTree().getModel().getRoot();
            if (window.goals().contextTree().getModel().getChildCount(root) == 0) {
                return false;
            }
            Object top = window.goals().contextTree().getModel().getChild(root, 0);
            return window.goals().contextTree().getModel().getChildCount(top) >= 3;
        });
        ContextRecord top = edt(() -> ContextTreeModel.recordOf(window.goals().contextTree().getModel().getChild(
                window.goals().contextTree().getModel().getRoot(), 0)));
        assertThat(top.getText()).startsWith("tidyUp");
        assertThat(top.getChildren()).extracting(ContextRecord::getText).anyMatch(t -> t.startsWith("fetch(self,mug"));
        await("the log shows the script's lines", () -> window.goals().log().getText().contains("INFO all tidy"));

        // the belief tab: a query and the history of what the goal changed
        edt(() -> {
            window.mainTabs().setSelectedIndex(2);
            window.beliefs().runQuery("located(What,shelf)");
            return null;
        });
        assertThat(edt(() -> window.beliefs().bindings().getRowCount())).isEqualTo(2);
        await("the history shows the goal's changes", () -> {
            HistoryTableModel h = window.beliefs().history();
            for (int i = 0; i < h.getRowCount(); i++) {
                if (Long.valueOf(g.id()).equals(h.getValueAt(i, HistoryTableModel.GOAL))
                        && "located(mug,shelf)".equals(h.getValueAt(i, HistoryTableModel.FACT))) {
                    return true;
                }
            }
            return false;
        });
    }

    @Test
    void actionsOpenAtTheirLineAndCanBeDuplicatedRemovedAndExported() throws Exception {
        ScriptEntry fetch = (ScriptEntry) gm.getActionDatabase().getEntries("fetch").get(0);
        DefaultMutableTreeNode node = edt(() -> window.actions().model().nodeOf(fetch));
        TreePath path = new TreePath(node.getPath());
        edt(() -> {
            window.actions().tree().expandPath(path.getParentPath());
            window.actions().tree().scrollPathToVisible(path);
            return null;
        });
        doubleClick(window.actions().tree(), path);
        await("the definition opens at its line", () -> window.editor().current() != null
                && window.editor().current().caretLineColumn()[0] == fetch.getDefinition().pos().line());
        assertThat(edt(() -> window.editor().current().title())).isEqualTo("manipulation.asl");

        assumeTrue(Fixtures.writerAvailable(), "AslWriter is not implemented in this build yet");
        edt(() -> {
            window.commands().duplicate(fetch);
            return null;
        });
        await("the copy is in the database and the tree", () -> gm.getActionDatabase().hasName("fetchCopy")
                && window.actions().model().nodeOf(gm.getActionDatabase().getEntries("fetchCopy").get(0)) != null);
        Path file = Path.of(fetch.getSource());
        assertThat(Files.readString(file)).contains("() = fetchCopy");
        assertThat(edt(() -> window.editor().current().isDirty())).isFalse();

        // Delete in the tree removes the selected action from the database (not from the file)
        ActionEntry copy = gm.getActionDatabase().getEntries("fetchCopy").get(0);
        edt(() -> {
            window.actions().reveal(copy);
            window.actions().tree().requestFocusInWindow();
            return null;
        });
        click(window.actions().tree(), edt(() -> window.actions().tree().getPathBounds(
                new TreePath(window.actions().model().nodeOf(copy).getPath()))));
        key(KeyEvent.VK_DELETE);
        await("removed from the database", () -> !gm.getActionDatabase().hasName("fetchCopy")
                && window.actions().model().nodeOf(copy) == null);
        assertThat(Files.readString(file)).contains("() = fetchCopy");

        // export two actions to a new file
        Path out = dir.resolve("exported.asl");
        dialogs.answer(out);
        edt(() -> {
            window.commands().export(List.of(fetch, gm.getActionDatabase().getEntries("driveTo").get(0)));
            return null;
        });
        assertThat(out).exists();
        assertThat(new io.goalmanager.asl.AslLoader().load(out).definitions()).hasSize(2);
        assertThat(dialogs.errors).isEmpty();
    }

    @Test
    void closingTheWindowAsksAboutUnsavedChangesThenCountsTheLatchDown() throws Exception {
        edt(() -> {
            window.commands().openFile(dir.resolve("robot/navigation.asl"), false);
            window.editor().current().textArea().insert("// more\n", 0);
            return null;
        });
        dialogs.answer(2); // Cancel: the window stays
        edt(() -> {
            window.dispatchEvent(new WindowEvent(window, WindowEvent.WINDOW_CLOSING));
            return null;
        });
        assertThat(edt(window::isDisplayable)).isTrue();
        assertThat(closed.getCount()).isEqualTo(1);
        dialogs.answer(1); // Discard
        edt(() -> {
            window.dispatchEvent(new WindowEvent(window, WindowEvent.WINDOW_CLOSING));
            return null;
        });
        assertThat(closed.await(5, TimeUnit.SECONDS)).isTrue();
        assertThat(edt(window::isDisplayable)).isFalse();
        assertThat(Files.readString(dir.resolve("robot/navigation.asl"))).doesNotStartWith("// more");
        assertThat(dialogs.asked).hasSize(2).allMatch(q -> q.contains("unsaved changes"));
    }

    @Test
    void aNewActionFromTheTemplateLoadsWithF5AndSavesToANewFile() throws Exception {
        dialogs.answer("greet");
        edt(() -> {
            window.commands().newAction(null);
            return null;
        });
        ScriptTab tab = edt(() -> window.editor().current());
        assertThat(tab.kind()).isEqualTo(ScriptTab.Kind.UNTITLED);
        assertThat(tab.title()).isEqualTo("greet");
        await("the template checks clean", () -> tab.problems().isEmpty());
        clickInto(tab.textArea());
        key(KeyEvent.VK_F5);
        await("F5 loads it", () -> gm.getActionDatabase().hasName("greet"));
        String untitled = gm.getActionDatabase().getEntries("greet").get(0).getSource();
        assertThat(untitled).startsWith("untitled-");
        await("the tree shows it", () -> window.actions().model().groupOf(untitled) != null);

        assumeTrue(Fixtures.writerAvailable(), "AslWriter is not implemented in this build yet");
        Path file = dir.resolve("robot/social.asl");
        dialogs.answer(file);
        keyWith(InputEvent.CTRL_DOWN_MASK, KeyEvent.VK_S); // no file yet: Save asks where
        await("saved to the file", () -> file.equals(tab.file()) && !tab.isDirty());
        assertThat(tab.kind()).isEqualTo(ScriptTab.Kind.FILE);
        assertThat(gm.getActionDatabase().getEntries("greet")).singleElement()
                .extracting(ActionEntry::getSource).isEqualTo(file.toString());
        await("the untitled group is gone", () -> window.actions().model().groupOf(untitled) == null
                && window.actions().model().groupOf(file.toString()) != null);
        assertThat(new io.goalmanager.asl.AslLoader().load(file).definitions()).extracting(d -> d.name())
                .containsExactly("greet");
        await("the file tree shows the new file", () -> window.files().model().nodeOf(file) != null);
    }

    @Test
    void contextMenusOfTheTrees() throws Exception {
        ActionEntry grasp = gm.getActionDatabase().getEntries("grasp").get(0);
        ScriptEntry explore = (ScriptEntry) gm.getActionDatabase().getEntries("exploreTo").get(0);
        // a primitive opens read-only, and cannot be duplicated
        edt(() -> {
            TreePath p = new TreePath(window.actions().model().nodeOf(grasp).getPath());
            window.actions().tree().setSelectionPath(p);
            javax.swing.JPopupMenu m = window.actions().menu(p);
            menuItem(m, "Open definition").doClick();
            assertThat(menuItem(m, "Duplicate").isEnabled()).isFalse();
            return null;
        });
        assumeTrue(Fixtures.writerAvailable(), "AslWriter is not implemented in this build yet");
        ScriptTab primitive = edt(() -> window.editor().current());
        assertThat(primitive.kind()).isEqualTo(ScriptTab.Kind.READ_ONLY);
        assertThat(primitive.text()).contains("TestArm.grasp(Symbol)").contains("success : gripped(?actor,?object);").doesNotContain("benefit");
        assertThat(edt(() -> primitive.textArea().isEditable())).isFalse();

        // delete a script from its file, from the action's context menu
        dialogs.answer(0); // yes, delete
        edt(() -> {
            TreePath p = new TreePath(window.actions().model().nodeOf(explore).getPath());
            window.actions().tree().setSelectionPath(p);
            menuItem(window.actions().menu(p), "Delete exploreTo from its file\u2026").doClick();
            return null;
        });
        await("gone from the database", () -> !gm.getActionDatabase().hasName("exploreTo"));
        Path nav = Path.of(explore.getSource());
        assertThat(Files.readString(nav)).doesNotContain("exploreTo").contains("driveTo");
        // Undo in the tab brings it back; saving makes it stick
        edt(() -> {
            window.editor().current().textArea().undoLastAction();
            return null;
        });
        keyWith(InputEvent.CTRL_DOWN_MASK, KeyEvent.VK_S);
        await("back after undo and save", () -> gm.getActionDatabase().hasName("exploreTo"));

        // the file tree: remove a file's actions from the database, load them again
        Path manip = dir.resolve("robot/manipulation.asl");
        edt(() -> {
            TreePath p = new TreePath(window.files().model().nodeOf(manip).getPath());
            menuItem(window.files().menu(p), "Remove from the Action Database").doClick();
            return null;
        });
        await("unloaded", () -> !gm.getActionDatabase().hasName("fetch")
                && window.actions().model().groupOf(manip.toString()) == null);
        edt(() -> {
            TreePath p = new TreePath(window.files().model().nodeOf(manip).getPath());
            menuItem(window.files().menu(p), "Load into the Action Database").doClick();
            return null;
        });
        await("loaded again", () -> gm.getActionDatabase().hasName("fetch"));
        assertThat(dialogs.errors).isEmpty();
    }

    // ------------------------------------------------------------------ helpers

    private static javax.swing.JMenuItem menuItem(javax.swing.JPopupMenu m, String text) {
        for (Component c : m.getComponents()) {
            if (c instanceof javax.swing.JMenuItem && text.equals(((javax.swing.JMenuItem) c).getText())) {
                return (javax.swing.JMenuItem) c;
            }
        }
        throw new AssertionError("no menu item " + text);
    }

    private static <T> T edt(Supplier<T> s) {
        return GoalManagerEditor.onEdt(s);
    }

    private void await(String what, BooleanSupplier condition) {
        awaitLong(what, condition, 5_000);
    }

    private void awaitLong(String what, BooleanSupplier condition, long millis) {
        long end = System.currentTimeMillis() + millis;
        while (!edt(condition::getAsBoolean)) {
            if (System.currentTimeMillis() > end) {
                throw new AssertionError("timed out waiting until " + what + "; status: " + edt(window::statusText));
            }
            robot.delay(25);
        }
    }

    private static Component find(java.awt.Container c, String name) {
        for (Component k : c.getComponents()) {
            if (name.equals(k.getName())) {
                return k;
            }
            if (k instanceof java.awt.Container) {
                Component f = find((java.awt.Container) k, name);
                if (f != null) {
                    return f;
                }
            }
        }
        return null;
    }

    private void doubleClick(JTree tree, TreePath path) {
        aim(tree, () -> {
            tree.scrollPathToVisible(path);
            Rectangle r = tree.getPathBounds(path);
            return r == null ? new Rectangle() : r;
        });
        robot.setAutoDelay(0);
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        robot.delay(30);
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        robot.setAutoDelay(15);
        robot.waitForIdle();
    }

    private void click(Component c) {
        aim(c, () -> new Rectangle(0, 0, c.getWidth(), c.getHeight()));
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        robot.waitForIdle();
    }

    /**
     * Moves the pointer into an area of a component, again until it is there: a panel shown a
     * moment ago may still be laid out (its split panes take their proportions once shown).
     */
    private void aim(Component c, Supplier<Rectangle> area) {
        for (int attempt = 0; ; attempt++) {
            robot.waitForIdle();
            Rectangle r = edt(area);
            boolean laidOut = r.width > 0 && r.height > 0;
            if (laidOut) {
                moveTo(c, r.x + Math.min(r.width / 2, 40), r.y + r.height / 2);
                robot.waitForIdle();
                robot.delay(50);
                boolean inside = edt(() -> {
                    if (!c.isShowing()) {
                        return false;
                    }
                    Point p = java.awt.MouseInfo.getPointerInfo().getLocation();
                    Point inRoot = new Point(p);
                    SwingUtilities.convertPointFromScreen(p, c);
                    SwingUtilities.convertPointFromScreen(inRoot, window.getRootPane());
                    // what is really under the pointer: c itself, not something covering it
                    Component under = SwingUtilities.getDeepestComponentAt(window.getRootPane(), inRoot.x, inRoot.y);
                    return area.get().contains(p) && under != null
                            && (under == c || SwingUtilities.isDescendingFrom(under, c));
                });
                if (inside) {
                    return;
                }
            }
            assertThat(attempt).as("the pointer reaches " + c.getName()).isLessThan(20);
            robot.delay(100);
        }
    }

    private void click(Component c, Rectangle r) {
        aim(c, () -> r);
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        robot.waitForIdle();
    }

    private void clickInto(Component c) {
        click(c, edt(() -> new Rectangle(c.getWidth() / 2, 10, 2, 2)));
    }

    private void moveTo(Component c, int x, int y) {
        Point p = edt(() -> {
            Point o = c.getLocationOnScreen();
            return new Point(o.x + x, o.y + y);
        });
        robot.mouseMove(p.x, p.y);
    }

    private void key(int code) {
        robot.waitForIdle();
        robot.keyPress(code);
        robot.keyRelease(code);
        robot.waitForIdle();
    }

    private void keyWith(int modifierMask, int code) {
        int mod = modifierMask == InputEvent.CTRL_DOWN_MASK ? KeyEvent.VK_CONTROL : KeyEvent.VK_SHIFT;
        robot.waitForIdle();
        robot.keyPress(mod);
        robot.keyPress(code);
        robot.keyRelease(code);
        robot.keyRelease(mod);
        robot.waitForIdle();
    }

}
