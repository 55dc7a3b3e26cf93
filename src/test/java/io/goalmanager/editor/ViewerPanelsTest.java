package io.goalmanager.editor;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.action.ActionStatus;
import io.goalmanager.goal.GoalStatus;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.function.BooleanSupplier;
import java.util.function.Supplier;
import javax.swing.SwingUtilities;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * The goal viewer and belief tab kept up to date by Goal Manager events, without a window: Swing
 * components and the event dispatch thread work without a screen.
 */
class ViewerPanelsTest {
    @TempDir
    Path dir;
    private GoalManagerImpl gm;
    private GoalViewerPanel goals;
    private BeliefPanel beliefs;

    @BeforeEach
    void setUp() {
        gm = Fixtures.robot(dir);
        // short steps: a goal is suspended between steps
        gm.loadScriptText("() = waitLong() {\n    while (true) {\n        op:sleep(20);\n    }\n}\n", "waiting");
        goals = edt(() -> new GoalViewerPanel(gm));
        beliefs = edt(() -> new BeliefPanel(gm.getStateMachine()));
    }

    @AfterEach
    void tearDown() {
        edt(() -> {
            goals.dispose();
            beliefs.dispose();
            return null;
        });
        gm.close();
    }

    private static <T> T edt(Supplier<T> s) {
        return GoalManagerEditor.onEdt(s);
    }

    private static void await(String what, BooleanSupplier c) throws InterruptedException {
        long end = System.currentTimeMillis() + 20_000;
        while (!edt(c::getAsBoolean)) {
            if (System.currentTimeMillis() > end) {
                throw new AssertionError("timed out waiting until " + what);
            }
            Thread.sleep(20);
        }
    }

    @Test
    void aGoalSubmittedInTheViewerIsFollowedToItsEnd() throws Exception {
        edt(() -> {
            goals.goalField().setText("tidyUp(self)");
            goals.submit();
            return null;
        });
        assertThat(edt(() -> goals.goals().getRowCount())).isEqualTo(1);
        assertThat(edt(() -> goals.selected().goal())).isEqualTo("tidyUp(self)");
        await("the goal succeeds", () -> goals.goals().goalAt(0).status() == GoalStatus.SUCCEEDED);
        assertThat(edt(() -> goals.goals().goalAt(0).actionStatus())).isEqualTo(ActionStatus.SUCCESS);
        await("its steps are in the context tree", () -> goals.contextTree().getModel()
                .getChildCount(goals.contextTree().getModel().getRoot()) == 1);
        await("the log shows the script's lines", () -> goals.log().getText().contains("[goal 1] INFO all tidy"));
    }

    @Test
    void goalsSubmittedElsewhereAppearAndFollowTheirEvents() throws Exception {
        long id = gm.submitGoal("waitLong(self)");
        await("the goal appears", () -> goals.goals().rowOf(id) >= 0);
        await("it runs", () -> goals.goals().goalAt(goals.goals().rowOf(id)).status() == GoalStatus.ACTIVE);
        gm.suspendGoal(id);
        await("it is suspended", () -> goals.goals().goalAt(goals.goals().rowOf(id)).status() == GoalStatus.SUSPENDED);
        gm.resumeGoal(id);
        await("it runs again", () -> goals.goals().goalAt(goals.goals().rowOf(id)).status() == GoalStatus.ACTIVE);
        gm.cancelGoal(id);
        await("it is cancelled", () -> goals.goals().goalAt(goals.goals().rowOf(id)).status() == GoalStatus.CANCELED);
    }

    @Test
    void aMalformedGoalIsReportedNotSubmitted() {
        edt(() -> {
            goals.goalField().setText("at(self,");
            goals.submit();
            return null;
        });
        assertThat(gm.getGoals()).isEmpty();
        assertThat(edt(() -> goals.goals().getRowCount())).isZero();
    }

    @Test
    void theViewerLetsGoOfTheGoalManagerWhenDisposed() throws Exception {
        edt(() -> {
            goals.dispose();
            return null;
        });
        gm.submitGoal("waitLong(self)");
        Thread.sleep(300);
        SwingUtilities.invokeAndWait(() -> { });
        assertThat(edt(() -> goals.goals().getRowCount())).isZero();
    }

    @Test
    void theBeliefTabAnswersQueriesLiveAndShowsTheHistory() throws Exception {
        edt(() -> {
            beliefs.runQuery("located(What,Where)");
            return null;
        });
        assertThat(edt(() -> beliefs.bindings().getRowCount())).isEqualTo(2);
        assertThat(edt(() -> beliefs.bindings().getColumnName(0))).isEqualTo("What");
        gm.getStateMachine().assertFact("located(cup,sink)");
        await("the live query sees the new fact", () -> beliefs.bindings().getRowCount() == 3);
        await("the history shows it", () -> {
            HistoryTableModel h = beliefs.history();
            return h.getRowCount() > 0 && "located(cup,sink)".equals(h.getValueAt(h.getRowCount() - 1, HistoryTableModel.FACT));
        });
        edt(() -> {
            beliefs.runQuery("located(cup,");
            return null;
        });
        assertThat(edt(() -> beliefs.answer().getText())).startsWith("Cannot ask");
    }

    @Test
    void theEdtQueueHandsOverInBatchesInOrder() throws Exception {
        List<List<Integer>> batches = new ArrayList<>();
        EdtQueue<Integer> q = new EdtQueue<>(batches::add);
        SwingUtilities.invokeAndWait(() -> {
            for (int i = 0; i < 100; i++) {
                q.offer(i); // offered during one event: handed over together, after it
            }
        });
        SwingUtilities.invokeAndWait(() -> { });
        assertThat(batches).hasSize(1);
        assertThat(batches.get(0)).hasSize(100).startsWith(0, 1, 2).endsWith(99);
        q.close();
        q.offer(5);
        SwingUtilities.invokeAndWait(() -> { });
        assertThat(batches).hasSize(1);
    }
}
