package io.goalmanager.editor;

import org.fife.ui.rtextarea.SearchContext;
import org.fife.ui.rtextarea.SearchEngine;

import javax.swing.AbstractAction;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JComponent;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JSplitPane;
import javax.swing.JTabbedPane;
import javax.swing.JTable;
import javax.swing.JTextField;
import javax.swing.KeyStroke;
import javax.swing.ListSelectionModel;
import javax.swing.SwingConstants;
import javax.swing.table.AbstractTableModel;
import javax.swing.table.DefaultTableCellRenderer;
import java.awt.BorderLayout;
import java.awt.CardLayout;
import java.awt.Component;
import java.awt.FlowLayout;
import java.awt.event.ActionEvent;
import java.awt.event.KeyEvent;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;

/**
 * The right-hand script editor: one tab per open script, the problem list of the selected tab
 * below (double-click a problem to go to it), and a find bar (Ctrl+F).
 */
final class ScriptEditorPanel extends JPanel {
    private final JTabbedPane tabs = new JTabbedPane(JTabbedPane.TOP, JTabbedPane.SCROLL_TAB_LAYOUT);
    private final ProblemsModel problems = new ProblemsModel();
    private final JTable problemTable = new JTable(problems);
    private final JLabel problemTitle = new JLabel("Problems");
    private final JPanel cards = new JPanel(new CardLayout());
    private final JPanel findBar = new JPanel(new FlowLayout(FlowLayout.LEADING, 4, 2));
    private final JTextField findField = new JTextField(24);
    private final List<Runnable> listeners = new CopyOnWriteArrayList<>();

    ScriptEditorPanel() {
        super(new BorderLayout());
        tabs.setName("scriptTabs");
        problemTable.setName("problems");
        JLabel empty = new JLabel("<html><div style='text-align:center;color:#777'>Double-click a script file or an "
                + "action on the left to open it here.<br><br>Ctrl+N starts a new action from a template.</div></html>",
                SwingConstants.CENTER);
        cards.add(empty, "empty");
        JPanel editor = new JPanel(new BorderLayout());
        editor.add(tabs, BorderLayout.CENTER);
        editor.add(findBar, BorderLayout.PAGE_END);
        cards.add(editor, "tabs");
        buildFindBar();

        problemTable.setSelectionMode(ListSelectionModel.SINGLE_SELECTION);
        problemTable.setFillsViewportHeight(true);
        problemTable.setShowGrid(false);
        problemTable.getColumnModel().getColumn(0).setMaxWidth(80);
        problemTable.getColumnModel().getColumn(0).setPreferredWidth(80);
        problemTable.getColumnModel().getColumn(1).setMaxWidth(90);
        problemTable.getColumnModel().getColumn(1).setPreferredWidth(70);
        problemTable.getColumnModel().getColumn(0).setCellRenderer(new DefaultTableCellRenderer() {
            @Override
            public Component getTableCellRendererComponent(JTable t, Object v, boolean sel, boolean focus, int r, int c) {
                super.getTableCellRendererComponent(t, v, sel, focus, r, c);
                boolean error = "error".equals(v);
                setIcon(EditorLook.dot(error ? EditorLook.RED : EditorLook.AMBER));
                return this;
            }
        });
        problemTable.addMouseListener(new MouseAdapter() {
            @Override
            public void mouseClicked(MouseEvent e) {
                if (e.getClickCount() == 2) {
                    goToSelectedProblem();
                }
            }
        });
        problemTable.getInputMap(JComponent.WHEN_FOCUSED).put(KeyStroke.getKeyStroke(KeyEvent.VK_ENTER, 0), "goTo");
        problemTable.getActionMap().put("goTo", new AbstractAction() {
            @Override
            public void actionPerformed(ActionEvent e) {
                goToSelectedProblem();
            }
        });
        JPanel bottom = new JPanel(new BorderLayout());
        problemTitle.setBorder(BorderFactory.createEmptyBorder(3, 6, 3, 6));
        bottom.add(problemTitle, BorderLayout.PAGE_START);
        bottom.add(new JScrollPane(problemTable), BorderLayout.CENTER);
        // the text gets the room: the problem list starts a few rows high
        bottom.setPreferredSize(new java.awt.Dimension(400, 130));
        bottom.setMinimumSize(new java.awt.Dimension(100, 60));

        JSplitPane split = SplitPanes.of(JSplitPane.VERTICAL_SPLIT, cards, bottom, 0.8);
        add(split, BorderLayout.CENTER);
        tabs.addChangeListener(e -> {
            updateProblems();
            fire();
        });
        showCards();
    }

    private void buildFindBar() {
        findBar.setVisible(false);
        findField.setName("findField");
        findBar.add(new JLabel("Find:"));
        findBar.add(findField);
        JButton next = new JButton("Next");
        JButton prev = new JButton("Previous");
        JButton close = new JButton("Close");
        findBar.add(next);
        findBar.add(prev);
        findBar.add(close);
        next.addActionListener(e -> find(true));
        prev.addActionListener(e -> find(false));
        close.addActionListener(e -> hideFind());
        findField.addActionListener(e -> find(true));
        findField.getInputMap().put(KeyStroke.getKeyStroke(KeyEvent.VK_ESCAPE, 0), "hide");
        findField.getActionMap().put("hide", new AbstractAction() {
            @Override
            public void actionPerformed(ActionEvent e) {
                hideFind();
            }
        });
    }

    /** Shows the find bar, filled with the selected text. */
    void showFind() {
        ScriptTab t = current();
        if (t == null) {
            return;
        }
        String sel = t.textArea().getSelectedText();
        if (sel != null && !sel.contains("\n")) {
            findField.setText(sel);
        }
        findBar.setVisible(true);
        findBar.revalidate();
        findField.selectAll();
        findField.requestFocusInWindow();
    }

    private void hideFind() {
        findBar.setVisible(false);
        ScriptTab t = current();
        if (t != null) {
            t.textArea().requestFocusInWindow();
        }
    }

    /** Finds the find field's text from the caret on, wrapping around; false when it is not there. */
    boolean find(boolean forward) {
        ScriptTab t = current();
        if (t == null || findField.getText().isEmpty()) {
            return false;
        }
        SearchContext c = new SearchContext(findField.getText());
        c.setSearchForward(forward);
        c.setSearchWrap(true);
        c.setMarkAll(true);
        return SearchEngine.find(t.textArea(), c).wasFound();
    }

    // ------------------------------------------------------------------ tabs

    /** The tab showing a file (whatever the spelling of its path), or null. */
    ScriptTab findFile(Path file) {
        Path want = file.toAbsolutePath().normalize();
        for (ScriptTab t : tabs()) {
            if (t.file() != null && t.file().toAbsolutePath().normalize().equals(want)) {
                return t;
            }
        }
        return null;
    }

    /** The tab titled so, or null. */
    ScriptTab findTitled(String title) {
        for (ScriptTab t : tabs()) {
            if (t.title().equals(title)) {
                return t;
            }
        }
        return null;
    }

    /** Adds a tab and selects it. */
    void add(ScriptTab t) {
        tabs.addTab(t.displayTitle(), t);
        int i = tabs.indexOfComponent(t);
        tabs.setToolTipTextAt(i, t.file() != null ? t.file().toString() : t.source());
        t.addChangeListener(() -> {
            int at = tabs.indexOfComponent(t);
            if (at >= 0) {
                tabs.setTitleAt(at, t.displayTitle());
                tabs.setToolTipTextAt(at, t.file() != null ? t.file().toString() : t.source());
            }
            if (t == current()) {
                updateProblems();
            }
            fire();
        });
        tabs.setSelectedComponent(t);
        showCards();
    }

    void select(ScriptTab t) {
        tabs.setSelectedComponent(t);
    }

    /** Removes a tab (without asking: the caller asks about unsaved changes). */
    void remove(ScriptTab t) {
        tabs.remove(t);
        showCards();
        updateProblems();
        fire();
    }

    /** The selected tab, or null. */
    ScriptTab current() {
        return (ScriptTab) tabs.getSelectedComponent();
    }

    /** Every tab, left to right. */
    List<ScriptTab> tabs() {
        List<ScriptTab> out = new ArrayList<>();
        for (int i = 0; i < tabs.getTabCount(); i++) {
            out.add((ScriptTab) tabs.getComponentAt(i));
        }
        return out;
    }

    /** Told when the selected tab, its title or its problems change. */
    void addChangeListener(Runnable r) {
        listeners.add(r);
    }

    private void fire() {
        for (Runnable r : listeners) {
            r.run();
        }
    }

    private void showCards() {
        ((CardLayout) cards.getLayout()).show(cards, tabs.getTabCount() == 0 ? "empty" : "tabs");
    }

    // ------------------------------------------------------------------ problems

    private void updateProblems() {
        ScriptTab t = current();
        List<ProblemMarker> list = t == null ? List.of() : t.problems();
        problems.set(list);
        long errors = list.stream().filter(ProblemMarker::isError).count();
        long warnings = list.size() - errors;
        problemTitle.setText(t == null ? "Problems"
                : "Problems of " + t.title() + ":  " + errors + (errors == 1 ? " error, " : " errors, ") + warnings
                + (warnings == 1 ? " warning" : " warnings"));
        problemTitle.setIcon(t == null ? null : EditorLook.dot(errors > 0 ? EditorLook.RED
                : warnings > 0 ? EditorLook.AMBER : EditorLook.GREEN));
    }

    private void goToSelectedProblem() {
        int row = problemTable.getSelectedRow();
        ScriptTab t = current();
        if (row >= 0 && t != null) {
            ProblemMarker m = problems.at(problemTable.convertRowIndexToModel(row));
            t.textArea().setCaretPosition(Math.min(m.offset(), t.textArea().getDocument().getLength()));
            t.goTo(m.line(), m.column());
        }
    }

    JTable problemTable() {
        return problemTable;
    }

    /** The problems of the selected tab as a table. */
    private static final class ProblemsModel extends AbstractTableModel {
        private List<ProblemMarker> rows = List.of();

        void set(List<ProblemMarker> list) {
            rows = list;
            fireTableDataChanged();
        }

        ProblemMarker at(int row) {
            return rows.get(row);
        }

        @Override
        public int getRowCount() {
            return rows.size();
        }

        @Override
        public int getColumnCount() {
            return 3;
        }

        @Override
        public String getColumnName(int c) {
            return c == 0 ? "Severity" : c == 1 ? "Line:Col" : "Message";
        }

        @Override
        public Object getValueAt(int r, int c) {
            ProblemMarker m = rows.get(r);
            return c == 0 ? (m.isError() ? "error" : "warning") : c == 1 ? m.line() + ":" + m.column() : m.message();
        }
    }
}
