package io.goalmanager.editor;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.action.ActionStatus;
import io.goalmanager.execution.ContextRecord;
import io.goalmanager.execution.ScriptLogListener;
import io.goalmanager.goal.ExecutionType;
import io.goalmanager.goal.Goal;
import io.goalmanager.goal.GoalInfo;
import io.goalmanager.goal.GoalListener;
import io.goalmanager.goal.GoalStatus;

import java.awt.BorderLayout;
import java.awt.Component;
import java.awt.FlowLayout;
import java.awt.Font;
import java.awt.event.ActionEvent;
import java.awt.event.KeyEvent;
import java.util.ArrayList;
import java.util.List;
import javax.swing.AbstractAction;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JComboBox;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JSplitPane;
import javax.swing.JTable;
import javax.swing.JTextArea;
import javax.swing.JTextField;
import javax.swing.JTree;
import javax.swing.KeyStroke;
import javax.swing.ListSelectionModel;
import javax.swing.Timer;
import javax.swing.event.TreeModelEvent;
import javax.swing.event.TreeModelListener;
import javax.swing.table.DefaultTableCellRenderer;
import javax.swing.tree.DefaultTreeCellRenderer;

/**
 * The goal viewer: submit a goal, see every goal with its status live, cancel, suspend or resume
 * the selected one, follow its context tree (each step's status, refreshed while it runs) and the
 * {@code op:log} lines of the scripts.
 *
 * <p>Goal events arrive on the Goal Manager's threads and are handed to the event dispatch thread
 * in batches; a Swing timer (4 times a second, only while a goal runs) refreshes action statuses,
 * times and the context tree. {@link #dispose()} removes the listeners and stops the timer.
 */
final class GoalViewerPanel extends JPanel {
    private static final int MAX_LOG_LINES = 5_000;

    private final GoalManagerImpl gm;
    private final GoalTableModel goals = new GoalTableModel(System::currentTimeMillis);
    private final JTable table = new JTable(goals);
    private final JTextField goalField = new JTextField(30);
    private final JComboBox<ExecutionType> type = new JComboBox<>(ExecutionType.values());
    private final JLabel message = new JLabel(" ");
    private final JButton cancel = new JButton("Cancel");
    private final JButton suspend = new JButton("Suspend");
    private final JButton resume = new JButton("Resume");
    private final JTree contextTree = new JTree(new ContextTreeModel(null));
    private final JLabel contextTitle = new JLabel("Context tree");
    private final JTextArea log = new JTextArea();
    private final EdtQueue<GoalInfo> goalEvents;
    private final EdtQueue<String> logLines;
    private final GoalListener goalListener;
    private final ScriptLogListener logListener;
    private final Timer timer;
    private final List<String> submitted = new ArrayList<>();
    private int historyIndex;
    private long shownGoal = -1;

    GoalViewerPanel(GoalManagerImpl gm) {
        super(new BorderLayout());
        this.gm = gm;
        goalField.setName("goalField");
        table.setName("goalTable");
        contextTree.setName("contextTree");
        log.setName("goalLog");
        cancel.setName("cancelGoal");
        suspend.setName("suspendGoal");
        resume.setName("resumeGoal");

        JButton submit = new JButton("Submit");
        submit.setName("submitGoal");
        goalField.setToolTipText("A goal: a state such as at(self,kitchen) or an action such as tidyUp(self). "
                + "Up and Down go through the goals submitted before.");
        submit.addActionListener(e -> submit());
        goalField.addActionListener(e -> submit());
        goalField.getInputMap().put(KeyStroke.getKeyStroke(KeyEvent.VK_UP, 0), "older");
        goalField.getInputMap().put(KeyStroke.getKeyStroke(KeyEvent.VK_DOWN, 0), "newer");
        goalField.getActionMap().put("older", new AbstractAction() {
            @Override
            public void actionPerformed(ActionEvent e) {
                history(-1);
            }
        });
        goalField.getActionMap().put("newer", new AbstractAction() {
            @Override
            public void actionPerformed(ActionEvent e) {
                history(1);
            }
        });
        // two rows that never wrap: the goal field takes the width, the buttons keep their size
        JPanel submitRow = new JPanel(new BorderLayout(6, 0));
        submitRow.setBorder(BorderFactory.createEmptyBorder(5, 8, 3, 8));
        submitRow.add(new JLabel("Goal:"), BorderLayout.LINE_START);
        submitRow.add(goalField, BorderLayout.CENTER);
        JPanel submitButtons = new JPanel(new FlowLayout(FlowLayout.TRAILING, 6, 0));
        submitButtons.add(type);
        submitButtons.add(submit);
        submitRow.add(submitButtons, BorderLayout.LINE_END);
        JPanel goalRow = new JPanel(new FlowLayout(FlowLayout.LEADING, 6, 0));
        goalRow.setBorder(BorderFactory.createEmptyBorder(0, 2, 4, 8));
        goalRow.add(new JLabel("Selected goal:"));
        goalRow.add(cancel);
        goalRow.add(suspend);
        goalRow.add(resume);
        message.setBorder(BorderFactory.createEmptyBorder(0, 12, 0, 0));
        goalRow.add(message);
        JPanel north = new JPanel(new BorderLayout());
        north.add(submitRow, BorderLayout.PAGE_START);
        north.add(goalRow, BorderLayout.PAGE_END);
        add(north, BorderLayout.PAGE_START);

        cancel.addActionListener(e -> onSelected(gm::cancelGoal, "cancel"));
        suspend.addActionListener(e -> onSelected(gm::suspendGoal, "suspend"));
        resume.addActionListener(e -> onSelected(gm::resumeGoal, "resume"));

        table.setSelectionMode(ListSelectionModel.SINGLE_SELECTION);
        table.setFillsViewportHeight(true);
        table.setAutoCreateRowSorter(true);
        table.setRowHeight(Math.max(table.getRowHeight(), 20));
        table.setPreferredScrollableViewportSize(new java.awt.Dimension(700, 180));
        int[] widths = {40, 260, 70, 100, 150, 240, 70};
        for (int i = 0; i < widths.length; i++) {
            table.getColumnModel().getColumn(i).setPreferredWidth(widths[i]);
        }
        table.getColumnModel().getColumn(0).setMaxWidth(70);
        DefaultTableCellRenderer status = new DefaultTableCellRenderer() {
            @Override
            public Component getTableCellRendererComponent(JTable t, Object v, boolean sel, boolean focus, int r, int c) {
                super.getTableCellRendererComponent(t, v, sel, focus, r, c);
                if (v instanceof GoalStatus) {
                    setIcon(EditorLook.dot(EditorLook.color((GoalStatus) v)));
                    setFont(getFont().deriveFont(Font.BOLD));
                } else if (v instanceof ActionStatus) {
                    setIcon(EditorLook.dot(EditorLook.color((ActionStatus) v)));
                } else {
                    setIcon(null);
                }
                return this;
            }
        };
        table.getColumnModel().getColumn(GoalTableModel.STATUS).setCellRenderer(status);
        table.getColumnModel().getColumn(GoalTableModel.ACTION_STATUS).setCellRenderer(status);
        table.getSelectionModel().addListSelectionListener(e -> {
            if (!e.getValueIsAdjusting()) {
                showSelected();
            }
        });

        contextTree.setCellRenderer(new ContextRenderer());
        contextTree.setRowHeight(0);
        contextTree.setRootVisible(true);
        contextTree.setShowsRootHandles(true);
        contextTree.getModel().addTreeModelListener(expandNew());
        contextTitle.setBorder(BorderFactory.createEmptyBorder(3, 6, 3, 6));
        contextTitle.setFont(contextTitle.getFont().deriveFont(Font.BOLD));
        JPanel ctx = new JPanel(new BorderLayout());
        ctx.add(contextTitle, BorderLayout.PAGE_START);
        ctx.add(new JScrollPane(contextTree), BorderLayout.CENTER);

        log.setEditable(false);
        log.setFont(new Font(Font.MONOSPACED, Font.PLAIN, 12));
        JLabel logTitle = new JLabel("Script log (op:log)");
        logTitle.setFont(logTitle.getFont().deriveFont(Font.BOLD));
        logTitle.setBorder(BorderFactory.createEmptyBorder(3, 6, 3, 6));
        JPanel logPanel = new JPanel(new BorderLayout());
        logPanel.add(logTitle, BorderLayout.PAGE_START);
        logPanel.add(new JScrollPane(log), BorderLayout.CENTER);

        JSplitPane bottom = SplitPanes.of(JSplitPane.HORIZONTAL_SPLIT, ctx, logPanel, 0.6);
        JSplitPane split = SplitPanes.of(JSplitPane.VERTICAL_SPLIT, new JScrollPane(table), bottom, 0.35);
        add(split, BorderLayout.CENTER);

        goalEvents = new EdtQueue<>(this::goalsChanged);
        logLines = new EdtQueue<>(this::appendLog);
        goalListener = goalEvents::offer;
        logListener = (id, level, text) -> logLines.offer("[goal " + id + "] " + level + " " + text);
        gm.addGoalListener(goalListener);
        gm.getEnvironment().addLogListener(logListener);
        goals.applyAll(gm.getGoals()); // after adding the listener, so no change is missed
        timer = new Timer(250, e -> tick());
        timer.setRepeats(true);
        updateButtons();
        if (!goals.runningIds().isEmpty()) {
            timer.start();
        }
    }

    GoalTableModel goals() {
        return goals;
    }

    JTable table() {
        return table;
    }

    JTextField goalField() {
        return goalField;
    }

    JTree contextTree() {
        return contextTree;
    }

    JTextArea log() {
        return log;
    }

    /** Submits the goal field's text; a malformed goal is reported, not thrown. */
    void submit() {
        String text = goalField.getText().strip();
        if (text.isEmpty()) {
            return;
        }
        long id;
        try {
            id = gm.submitGoal(text, (ExecutionType) type.getSelectedItem());
        } catch (IllegalArgumentException e) { // FolParseException among them
            message.setForeground(EditorLook.RED);
            message.setText("Not a goal: " + e.getMessage());
            return;
        }
        submitted.remove(text);
        submitted.add(text);
        historyIndex = submitted.size();
        message.setForeground(getForeground());
        message.setText("Submitted goal " + id + ": " + text);
        goalField.selectAll();
        Goal g = gm.getGoal(id);
        if (g != null) {
            goals.apply(g.info());
        }
        select(id);
        timer.start();
    }

    private void history(int step) {
        if (submitted.isEmpty()) {
            return;
        }
        historyIndex = Math.max(0, Math.min(submitted.size(), historyIndex + step));
        goalField.setText(historyIndex < submitted.size() ? submitted.get(historyIndex) : "");
    }

    /** Selects a goal's row. */
    void select(long id) {
        int row = goals.rowOf(id);
        if (row >= 0) {
            int view = table.convertRowIndexToView(row);
            table.getSelectionModel().setSelectionInterval(view, view);
            table.scrollRectToVisible(table.getCellRect(view, 0, true));
        }
    }

    /** The goal of the selected row, or null. */
    GoalInfo selected() {
        int row = table.getSelectedRow();
        return row < 0 ? null : goals.goalAt(table.convertRowIndexToModel(row));
    }

    private void onSelected(java.util.function.LongPredicate action, String what) {
        GoalInfo g = selected();
        if (g == null) {
            return;
        }
        boolean ok = action.test(g.id());
        message.setForeground(ok ? getForeground() : EditorLook.RED);
        message.setText(ok ? "Asked goal " + g.id() + " to " + what : "Goal " + g.id() + " cannot " + what + " now ("
                + gm.getGoalStatus(g.id()) + ")");
        Goal goal = gm.getGoal(g.id());
        if (goal != null) {
            goals.apply(goal.info());
        }
        timer.start();
    }

    private void goalsChanged(List<GoalInfo> batch) {
        goals.applyAll(batch);
        updateButtons();
        if (!goals.runningIds().isEmpty()) {
            timer.start();
        }
        GoalInfo sel = selected();
        if (sel != null) {
            for (GoalInfo g : batch) {
                if (g.id() == sel.id()) {
                    refreshContext();
                    break;
                }
            }
        }
    }

    /** Refreshes running goals; stops itself when none is left. */
    private void tick() {
        List<Long> running = goals.runningIds();
        for (long id : running) {
            Goal g = gm.getGoal(id);
            if (g != null) {
                goals.apply(g.info());
            }
        }
        goals.tick();
        refreshContext();
        updateButtons();
        if (goals.runningIds().isEmpty()) {
            timer.stop();
        }
    }

    private void showSelected() {
        GoalInfo g = selected();
        long id = g == null ? -1 : g.id();
        if (id != shownGoal) {
            shownGoal = id;
            Goal goal = id < 0 ? null : gm.getGoal(id);
            ContextTreeModel m = new ContextTreeModel(goal == null ? null : goal.getContextTree());
            m.addTreeModelListener(expandNew());
            contextTree.setModel(m);
            expandAll();
            contextTitle.setText(g == null ? "Context tree" : "Context tree of goal " + g.id() + ": " + g.goal());
        }
        updateButtons();
    }

    private void refreshContext() {
        if (contextTree.getModel() instanceof ContextTreeModel) {
            ((ContextTreeModel) contextTree.getModel()).refresh();
        }
    }

    private TreeModelListener expandNew() {
        return new TreeModelListener() {
            @Override
            public void treeNodesInserted(TreeModelEvent e) {
                // steps appear expanded, so that a running goal can be followed without clicking
                contextTree.expandPath(e.getTreePath());
            }

            @Override
            public void treeNodesChanged(TreeModelEvent e) {
            }

            @Override
            public void treeNodesRemoved(TreeModelEvent e) {
            }

            @Override
            public void treeStructureChanged(TreeModelEvent e) {
            }
        };
    }

    private void expandAll() {
        for (int i = 0; i < contextTree.getRowCount(); i++) {
            contextTree.expandRow(i);
        }
    }

    private void updateButtons() {
        GoalInfo g = selected();
        GoalStatus s = g == null ? null : gm.getGoalStatus(g.id());
        boolean live = s != null && !s.isTerminated();
        cancel.setEnabled(live);
        suspend.setEnabled(live && s != GoalStatus.SUSPENDED);
        resume.setEnabled(s == GoalStatus.SUSPENDED);
    }

    private void appendLog(List<String> lines) {
        for (String l : lines) {
            log.append(l);
            log.append("\n");
        }
        int extra = log.getLineCount() - MAX_LOG_LINES;
        if (extra > 0) {
            try {
                log.replaceRange("", 0, log.getLineStartOffset(extra));
            } catch (javax.swing.text.BadLocationException e) {
                log.setText("");
            }
        }
        log.setCaretPosition(log.getDocument().getLength());
    }

    /** Removes the listeners from the Goal Manager and stops the timer. */
    void dispose() {
        timer.stop();
        goalEvents.close();
        logLines.close();
        gm.removeGoalListener(goalListener);
        gm.getEnvironment().removeLogListener(logListener);
    }

    /**
     * A status dot and the step's call, status, time and fail condition; the root (the goal) with
     * the goal's status from the table.
     */
    private final class ContextRenderer extends DefaultTreeCellRenderer {
        @Override
        public Component getTreeCellRendererComponent(JTree tree, Object value, boolean sel, boolean expanded,
                                                      boolean leaf, int row, boolean focus) {
            super.getTreeCellRendererComponent(tree, value, sel, expanded, leaf, row, focus);
            ContextRecord r = ContextTreeModel.recordOf(value);
            if (r == null) {
                setText("(select a goal to see its steps)");
                setIcon(null);
                return this;
            }
            int goalRow = goals.rowOf(shownGoal);
            if (r.getKind() == ContextRecord.Kind.GOAL && goalRow >= 0) {
                GoalInfo g = goals.goalAt(goalRow);
                setText(ContextTreeModel.goalLabel(g, System.currentTimeMillis()));
                setIcon(EditorLook.dot(EditorLook.color(g.status())));
                setFont(tree.getFont().deriveFont(Font.BOLD));
                return this;
            }
            setText(ContextTreeModel.label(r, System.currentTimeMillis()));
            setIcon(EditorLook.dot(EditorLook.color(r.getStatus())));
            setFont(tree.getFont());
            return this;
        }
    }
}
