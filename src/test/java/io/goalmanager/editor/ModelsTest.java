package io.goalmanager.editor;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.action.ActionStatus;
import io.goalmanager.db.ActionEntry;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;
import io.goalmanager.goal.ExecutionType;
import io.goalmanager.goal.GoalInfo;
import io.goalmanager.goal.GoalStatus;
import io.goalmanager.state.ChangeCause;
import io.goalmanager.state.StateChange;
import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import javax.swing.event.TableModelEvent;

import static org.assertj.core.api.Assertions.assertThat;

/** The table models of the goal viewer and the belief tab, without a screen. */
class ModelsTest {
    private static GoalInfo info(long id, GoalStatus s, ActionStatus a, String fail) {
        return new GoalInfo(id, "at(self,k" + id + ")", "self", ExecutionType.ACT, s, a, fail, 1000, s == GoalStatus.PENDING ? 0 : 1000,
                s.isTerminated() ? 1500 : 0);
    }

    @Test
    void goalRowsFollowEventsInIdOrder() {
        GoalTableModel m = new GoalTableModel(() -> 2000);
        List<TableModelEvent> events = new ArrayList<>();
        m.addTableModelListener(events::add);
        m.apply(info(2, GoalStatus.PENDING, ActionStatus.INITIALIZED, null));
        m.apply(info(1, GoalStatus.ACTIVE, ActionStatus.PROGRESS, null));
        assertThat(m.getRowCount()).isEqualTo(2);
        assertThat(m.getValueAt(0, GoalTableModel.ID)).isEqualTo(1L);
        assertThat(m.rowOf(2)).isEqualTo(1);
        assertThat(events).extracting(TableModelEvent::getType).containsExactly(TableModelEvent.INSERT, TableModelEvent.INSERT);

        m.apply(info(2, GoalStatus.FAILED, ActionStatus.FAIL_PRECONDITIONS, "not(at(self,hall))"));
        assertThat(m.getValueAt(1, GoalTableModel.STATUS)).isEqualTo(GoalStatus.FAILED);
        assertThat(m.getValueAt(1, GoalTableModel.ACTION_STATUS)).isEqualTo(ActionStatus.FAIL_PRECONDITIONS);
        assertThat(m.getValueAt(1, GoalTableModel.FAIL_CONDITION)).isEqualTo("not(at(self,hall))");
        assertThat(m.getValueAt(1, GoalTableModel.TIME)).isEqualTo("0.50 s");
        assertThat(m.getValueAt(0, GoalTableModel.TIME)).isEqualTo("1.00 s"); // running: up to the clock
        assertThat(events.get(2).getType()).isEqualTo(TableModelEvent.UPDATE);
        assertThat(m.runningIds()).containsExactly(1L);

        // a late snapshot from before the end does not undo it
        m.apply(info(2, GoalStatus.ACTIVE, ActionStatus.PROGRESS, null));
        assertThat(m.getValueAt(1, GoalTableModel.STATUS)).isEqualTo(GoalStatus.FAILED);
        assertThat(m.getColumnName(GoalTableModel.FAIL_CONDITION)).isEqualTo("Fail condition");
    }

    @Test
    void historyRowsStayInSequenceWithoutRepeatsAndWithinTheLimit() {
        HistoryTableModel h = new HistoryTableModel(3);
        Term f = new Term("at", new Symbol("self"), new Symbol("kitchen"));
        StateChange c1 = new StateChange(1, 0, StateChange.Kind.ASSERT, f, new ChangeCause(4, "driveTo(self,kitchen)"));
        StateChange c2 = new StateChange(2, 0, StateChange.Kind.RETRACT, f, ChangeCause.EXTERNAL);
        StateChange c3 = new StateChange(3, 0, StateChange.Kind.ASSERT, f, ChangeCause.EXTERNAL);
        StateChange c4 = new StateChange(4, 0, StateChange.Kind.ASSERT, f, ChangeCause.EXTERNAL);
        h.addAll(List.of(c2, c1));
        h.addAll(List.of(c1));
        assertThat(h.getRowCount()).isEqualTo(2);
        assertThat(h.getValueAt(0, HistoryTableModel.SEQUENCE)).isEqualTo(1L);
        assertThat(h.getValueAt(0, HistoryTableModel.CHANGE)).asString().startsWith("+");
        assertThat(h.getValueAt(0, HistoryTableModel.FACT)).isEqualTo("at(self,kitchen)");
        assertThat(h.getValueAt(0, HistoryTableModel.GOAL)).isEqualTo(4L);
        assertThat(h.getValueAt(0, HistoryTableModel.CAUSE)).isEqualTo("driveTo(self,kitchen)");
        assertThat(h.getValueAt(1, HistoryTableModel.GOAL)).isNull();
        h.addAll(List.of(c4, c3));
        assertThat(h.getRowCount()).isEqualTo(3);
        assertThat(h.changeAt(0).getSequence()).isEqualTo(2);
        assertThat(h.changeAt(2).getSequence()).isEqualTo(4);
    }

    @Test
    void bindingsColumnsFollowTheQuery() {
        BindingsTableModel b = new BindingsTableModel();
        b.setResult("at(Who,Where)", List.of(Map.of(new Variable("Where"), new Symbol("kitchen"),
                new Variable("Who"), new Symbol("self"))));
        assertThat(b.getColumnCount()).isEqualTo(2);
        assertThat(b.getColumnName(0)).isEqualTo("Who");
        assertThat(b.getValueAt(0, 1)).isEqualTo("kitchen");
        b.setResult("at(self,kitchen)", List.of(Map.of()));
        assertThat(b.getColumnName(0)).isEqualTo("holds");
        assertThat(b.getValueAt(0, 0)).isEqualTo("yes");
        b.setResult("at(self,mars)", List.of());
        assertThat(b.getValueAt(0, 0)).isEqualTo("no");
    }

    @Test
    void contextTreeFollowsARunningGoal() throws Exception {
        try (GoalManagerImpl gm = GoalManagerImpl.builder().build()) {
            gm.loadScriptText("() = step() {\n op:sleep(10);\n}\n() = twoSteps() {\n act:step();\n act:step();\n}\n", "t");
            long id = gm.submitGoal("twoSteps(self)");
            ContextTreeModel m = new ContextTreeModel(gm.getGoal(id).getContextTree());
            assertThat(gm.joinOnGoal(id, 10_000)).isEqualTo(GoalStatus.SUCCEEDED);
            m.refresh();
            Object root = m.getRoot();
            assertThat(m.getChildCount(root)).isEqualTo(1);
            Object top = m.getChild(root, 0);
            assertThat(ContextTreeModel.recordOf(top).getText()).contains("twoSteps");
            assertThat(m.getChildCount(top)).isEqualTo(2);
            assertThat(ContextTreeModel.recordOf(m.getChild(top, 1)).getStatus()).isEqualTo(ActionStatus.SUCCESS);
            assertThat(ContextTreeModel.label(ContextTreeModel.recordOf(top), 0)).contains("SUCCESS");
            int children = m.getChildCount(top);
            m.refresh(); // nothing new: nothing changes
            assertThat(m.getChildCount(top)).isEqualTo(children);
        }
    }

    @Test
    void entriesOfAGroupAreInDisplayOrder() {
        try (GoalManagerImpl gm = GoalManagerImpl.builder().build()) {
            gm.loadScriptText("() = b() {\n}\n() = a() {\n}\n", "t");
            ActionTreeModel m = new ActionTreeModel(s -> s);
            m.setEntries(gm.getActionDatabase().getEntries());
            assertThat(ActionTreeModel.entriesOf(m.groupOf("t"))).extracting(ActionEntry::getName).containsExactly("b", "a");
        }
    }
}
