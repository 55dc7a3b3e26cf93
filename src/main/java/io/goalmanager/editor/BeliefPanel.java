package io.goalmanager.editor;

import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Variable;
import io.goalmanager.state.StateChange;
import io.goalmanager.state.StateListener;
import io.goalmanager.state.StateMachine;

import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JCheckBox;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JSplitPane;
import javax.swing.JTable;
import javax.swing.JTextField;
import javax.swing.RowFilter;
import javax.swing.event.DocumentEvent;
import javax.swing.event.DocumentListener;
import javax.swing.table.DefaultTableCellRenderer;
import javax.swing.table.TableRowSorter;
import java.awt.BorderLayout;
import java.awt.Component;
import java.awt.FlowLayout;
import java.awt.Font;
import java.util.List;
import java.util.Map;
import java.util.regex.Pattern;

/**
 * The belief tab: ask the state a query and see the bindings (again after every change while
 * "live" is ticked), assert or retract a fact by hand, and read the state history: what changed,
 * when, and which goal and action caused it, filtered by any text.
 *
 * <p>State changes arrive on the threads that make them and are handed to the event dispatch
 * thread in batches. {@link #dispose()} removes the listener.
 */
final class BeliefPanel extends JPanel {
    private static final int HISTORY_ROWS = 20_000;

    private final StateMachine state;
    private final JTextField query = new JTextField(30);
    private final JLabel answer = new JLabel(" ");
    private final BindingsTableModel bindings = new BindingsTableModel();
    private final JCheckBox live = new JCheckBox("live", true);
    private final JTextField fact = new JTextField(24);
    private final HistoryTableModel history = new HistoryTableModel(HISTORY_ROWS);
    private final JTable historyTable = new JTable(history);
    private final TableRowSorter<HistoryTableModel> sorter = new TableRowSorter<>(history);
    private final JTextField historyFilter = new JTextField(20);
    private final JCheckBox follow = new JCheckBox("follow newest", true);
    private final EdtQueue<StateChange> changes;
    private final StateListener listener;
    private String lastQuery;

    BeliefPanel(StateMachine state) {
        super(new BorderLayout());
        this.state = state;
        query.setName("queryField");
        historyTable.setName("historyTable");
        fact.setName("factField");

        JButton ask = new JButton("Query");
        ask.setName("runQuery");
        ask.addActionListener(e -> runQuery(query.getText()));
        query.addActionListener(e -> runQuery(query.getText()));
        query.setToolTipText("A query with variables, such as at(X,Y) or at(self,?where); without variables it asks whether it holds");
        live.setToolTipText("Ask again whenever the state changes");
        JButton assertButton = new JButton("Assert");
        JButton retractButton = new JButton("Retract");
        assertButton.setName("assertFact");
        retractButton.setName("retractFact");
        assertButton.addActionListener(e -> change(true));
        retractButton.addActionListener(e -> change(false));
        fact.addActionListener(e -> change(true));
        fact.setToolTipText("A fact to assert (Enter) or retract, such as at(self,kitchen)");
        // rows that never wrap: the fields take the width, the buttons keep their size
        JLabel queryLabel = new JLabel("Query:");
        JLabel factLabel = new JLabel("Fact:");
        factLabel.setPreferredSize(queryLabel.getPreferredSize().width > factLabel.getPreferredSize().width
                ? queryLabel.getPreferredSize() : factLabel.getPreferredSize());
        queryLabel.setPreferredSize(factLabel.getPreferredSize());
        JPanel rows = new JPanel(new java.awt.GridLayout(2, 1, 0, 3));
        rows.setBorder(BorderFactory.createEmptyBorder(5, 8, 3, 8));
        JPanel queryButtons = buttons(ask, live);
        JPanel factButtons = buttons(assertButton, retractButton);
        int w = Math.max(queryButtons.getPreferredSize().width, factButtons.getPreferredSize().width);
        queryButtons.setPreferredSize(new java.awt.Dimension(w, queryButtons.getPreferredSize().height));
        factButtons.setPreferredSize(new java.awt.Dimension(w, factButtons.getPreferredSize().height));
        rows.add(row(queryLabel, query, queryButtons));
        rows.add(row(factLabel, fact, factButtons));
        JPanel queryPanel = new JPanel(new BorderLayout());
        queryPanel.add(rows, BorderLayout.PAGE_START);
        answer.setBorder(BorderFactory.createEmptyBorder(0, 8, 4, 8));
        queryPanel.add(answer, BorderLayout.PAGE_END);
        JTable bindingTable = new JTable(bindings);
        bindingTable.setName("bindingsTable");
        bindingTable.setFillsViewportHeight(true);
        queryPanel.add(new JScrollPane(bindingTable), BorderLayout.CENTER);

        historyTable.setRowSorter(sorter);
        historyTable.setFillsViewportHeight(true);
        int[] widths = {50, 90, 80, 260, 50, 300};
        for (int i = 0; i < widths.length; i++) {
            historyTable.getColumnModel().getColumn(i).setPreferredWidth(widths[i]);
        }
        historyTable.getColumnModel().getColumn(HistoryTableModel.CHANGE).setCellRenderer(new DefaultTableCellRenderer() {
            @Override
            public Component getTableCellRendererComponent(JTable t, Object v, boolean sel, boolean focus, int r, int c) {
                super.getTableCellRendererComponent(t, v, sel, focus, r, c);
                if (!sel) {
                    setForeground(String.valueOf(v).startsWith("+") ? EditorLook.GREEN : EditorLook.RED);
                }
                return this;
            }
        });
        historyFilter.setName("historyFilter");
        historyFilter.setToolTipText("Show only changes whose fact, goal or cause holds this text");
        historyFilter.getDocument().addDocumentListener(new DocumentListener() {
            @Override
            public void insertUpdate(DocumentEvent e) {
                filterHistory();
            }

            @Override
            public void removeUpdate(DocumentEvent e) {
                filterHistory();
            }

            @Override
            public void changedUpdate(DocumentEvent e) {
            }
        });
        JLabel historyTitle = new JLabel("State history");
        historyTitle.setFont(historyTitle.getFont().deriveFont(Font.BOLD));
        JPanel h = new JPanel(new FlowLayout(FlowLayout.LEADING, 6, 4));
        h.add(historyTitle);
        h.add(new JLabel("   Filter:"));
        h.add(historyFilter);
        h.add(follow);
        JPanel historyPanel = new JPanel(new BorderLayout());
        historyPanel.add(h, BorderLayout.PAGE_START);
        historyPanel.add(new JScrollPane(historyTable), BorderLayout.CENTER);

        JSplitPane split = SplitPanes.of(JSplitPane.VERTICAL_SPLIT, queryPanel, historyPanel, 0.35);
        add(split, BorderLayout.CENTER);

        changes = new EdtQueue<>(this::changed);
        listener = changes::offer;
        state.addListener(listener);
        history.addAll(state.getHistory()); // after adding the listener, so no change is missed
    }

    private static JPanel row(JLabel label, JTextField field, JPanel buttons) {
        JPanel row = new JPanel(new BorderLayout(6, 0));
        row.add(label, BorderLayout.LINE_START);
        row.add(field, BorderLayout.CENTER);
        row.add(buttons, BorderLayout.LINE_END);
        return row;
    }

    private static JPanel buttons(java.awt.Component... buttons) {
        JPanel b = new JPanel(new FlowLayout(FlowLayout.LEADING, 6, 0));
        for (java.awt.Component c : buttons) {
            b.add(c);
        }
        return b;
    }

    JTextField queryField() {
        return query;
    }

    BindingsTableModel bindings() {
        return bindings;
    }

    HistoryTableModel history() {
        return history;
    }

    JLabel answer() {
        return answer;
    }

    /** Asks the state; a malformed query is reported, not thrown. */
    void runQuery(String text) {
        String t = text.strip();
        if (t.isEmpty()) {
            lastQuery = null;
            bindings.clear();
            answer.setText(" ");
            return;
        }
        try {
            List<Map<Variable, Symbol>> result = state.query(t);
            bindings.setResult(t, result);
            answer.setForeground(getForeground());
            boolean vars = bindings.getColumnCount() > 0 && !"holds".equals(bindings.getColumnName(0));
            answer.setText(vars ? result.size() + " solution" + (result.size() == 1 ? "" : "s") + " of " + t
                    : t + (result.isEmpty() ? " does not hold" : " holds"));
            lastQuery = t;
        } catch (RuntimeException e) {
            lastQuery = null;
            bindings.clear();
            answer.setForeground(EditorLook.RED);
            answer.setText("Cannot ask " + t + ": " + e.getMessage());
        }
    }

    private void change(boolean add) {
        String f = fact.getText().strip();
        if (f.isEmpty()) {
            return;
        }
        try {
            boolean changed = add ? state.assertFact(f) : state.retractFact(f);
            answer.setForeground(getForeground());
            answer.setText((add ? "Asserted " : "Retracted ") + f + (changed ? "" : " (no change: it "
                    + (add ? "held already)" : "did not hold)")));
        } catch (RuntimeException e) {
            answer.setForeground(EditorLook.RED);
            answer.setText("Cannot " + (add ? "assert " : "retract ") + f + ": " + e.getMessage());
        }
    }

    private void changed(List<StateChange> batch) {
        history.addAll(batch);
        if (follow.isSelected() && historyTable.getRowCount() > 0) {
            historyTable.scrollRectToVisible(historyTable.getCellRect(historyTable.getRowCount() - 1, 0, true));
        }
        if (live.isSelected() && lastQuery != null) {
            runQuery(lastQuery);
        }
    }

    private void filterHistory() {
        String f = historyFilter.getText().strip();
        sorter.setRowFilter(f.isEmpty() ? null : RowFilter.regexFilter("(?i)" + Pattern.quote(f)));
    }

    /** Removes the listener from the state machine. */
    void dispose() {
        changes.close();
        state.removeListener(listener);
    }
}
