package io.goalmanager.editor;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.db.ActionDatabase;
import io.goalmanager.db.ActionEntry;
import io.goalmanager.db.DatabaseListener;

import javax.swing.BorderFactory;
import javax.swing.JFrame;
import javax.swing.JLabel;
import javax.swing.JMenu;
import javax.swing.JMenuBar;
import javax.swing.JMenuItem;
import javax.swing.JPanel;
import javax.swing.JSplitPane;
import javax.swing.JTabbedPane;
import javax.swing.KeyStroke;
import javax.swing.WindowConstants;
import java.awt.BorderLayout;
import java.awt.Dimension;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import java.nio.file.Path;
import java.util.List;

/**
 * The Goal Manager GUI/Editor window ({@code docs/editor.md}): top left the Action Database,
 * bottom left the script files, on the right the script editor, the goal viewer and the belief
 * tab; a menu bar and a status line.
 *
 * <p>Made and used on the event dispatch thread only. Closing it asks about unsaved changes,
 * removes every listener it added to the Goal Manager, stops its timers and then runs the
 * {@code onClosed} callback (the command line ends the process there). The window starts no
 * threads of its own.
 */
final class EditorWindow extends JFrame {
    /** An event of the Action Database: an entry added (true) or removed (false). */
    private record DbEvent(ActionEntry entry, boolean added) {
    }

    private final GoalManagerImpl gm;
    private final EditorWorkspace ws;
    private final ScriptEditorPanel editor = new ScriptEditorPanel();
    private final ScriptCommands commands;
    private final ActionTreePanel actions;
    private final ScriptFilesPanel files;
    private final GoalViewerPanel goals;
    private final BeliefPanel beliefs;
    private final JTabbedPane right = new JTabbedPane();
    private final JLabel status = new JLabel(" ");
    private final JLabel position = new JLabel(" ");
    private final JLabel counts = new JLabel(" ");
    private final EdtQueue<DbEvent> dbEvents;
    private final DatabaseListener dbListener;
    private final EditorDialogs dialogs;
    private final Runnable onClosed;
    private boolean cleanedUp;

    /**
     * @param onClosed run once the window has closed and let go of the Goal Manager
     */
    EditorWindow(GoalManagerImpl gm, EditorDialogs dialogs, Runnable onClosed) {
        super("Goal Manager \u2014 agent " + gm.getAgentName());
        this.gm = gm;
        this.dialogs = dialogs;
        this.onClosed = onClosed;
        this.ws = new EditorWorkspace(gm);
        setName("goalManagerEditor");
        status.setName("status");
        this.commands = new ScriptCommands(ws, editor, dialogs, this, this::say, this::filesChanged);
        ActionTreeModel model = new ActionTreeModel(this::fileLabel);
        this.actions = new ActionTreePanel(model, commands);
        this.files = new ScriptFilesPanel(commands);
        this.goals = new GoalViewerPanel(gm);
        this.beliefs = new BeliefPanel(gm.getStateMachine());

        ActionDatabase db = gm.getActionDatabase();
        dbEvents = new EdtQueue<>(this::databaseChanged);
        dbListener = new DatabaseListener() {
            @Override
            public void entryAdded(ActionEntry entry) {
                dbEvents.offer(new DbEvent(entry, true));
            }

            @Override
            public void entryRemoved(ActionEntry entry) {
                dbEvents.offer(new DbEvent(entry, false));
            }
        };
        db.addListener(dbListener);
        model.setEntries(db.getEntries()); // after adding the listener, so no change is missed
        for (javax.swing.tree.DefaultMutableTreeNode g : model.groupNodes()) {
            if (model.groupNodes().size() <= 6) {
                actions.tree().expandPath(new javax.swing.tree.TreePath(g.getPath()));
            }
        }

        JSplitPane left = SplitPanes.of(JSplitPane.VERTICAL_SPLIT, actions, files, 0.62);
        right.setName("mainTabs");
        right.addTab("Editor", editor);
        right.addTab("Goals", goals);
        right.addTab("Beliefs", beliefs);
        JSplitPane main = new JSplitPane(JSplitPane.HORIZONTAL_SPLIT, left, right);
        main.setDividerLocation(380);
        main.setBorder(null);

        JPanel statusBar = new JPanel(new BorderLayout(12, 0));
        statusBar.setBorder(BorderFactory.createCompoundBorder(BorderFactory.createMatteBorder(1, 0, 0, 0,
                new java.awt.Color(0xd0d0d0)), BorderFactory.createEmptyBorder(3, 8, 3, 8)));
        statusBar.add(status, BorderLayout.CENTER);
        JPanel east = new JPanel(new BorderLayout(16, 0));
        east.add(position, BorderLayout.LINE_START);
        east.add(counts, BorderLayout.LINE_END);
        statusBar.add(east, BorderLayout.LINE_END);

        getContentPane().add(main, BorderLayout.CENTER);
        getContentPane().add(statusBar, BorderLayout.PAGE_END);
        setJMenuBar(menus());
        editor.addChangeListener(this::editorChanged);
        updateCounts();

        setDefaultCloseOperation(WindowConstants.DO_NOTHING_ON_CLOSE);
        addWindowListener(new WindowAdapter() {
            @Override
            public void windowClosing(WindowEvent e) {
                if (commands.closeAll()) {
                    dispose();
                }
            }

            @Override
            public void windowClosed(WindowEvent e) {
                cleanUp();
            }
        });
        // large enough for the three panes, never larger than the screen
        java.awt.Rectangle screen = java.awt.GraphicsEnvironment.getLocalGraphicsEnvironment().getMaximumWindowBounds();
        setPreferredSize(new Dimension(Math.min(1400, screen.width), Math.min(880, screen.height)));
        // sized and placed before it is made displayable: moving a window that has its X peer
        // already can leave AWT and the X server disagreeing about where it is (no window manager)
        setSize(getPreferredSize());
        setLocationRelativeTo(null);
        say("Double-click a script file to open and load it, an action to open its definition. "
                + "Right-click for more.");
    }

    // ------------------------------------------------------------------ accessors (tests, the entry point)

    EditorWorkspace workspace() {
        return ws;
    }

    ScriptCommands commands() {
        return commands;
    }

    ScriptEditorPanel editor() {
        return editor;
    }

    ActionTreePanel actions() {
        return actions;
    }

    ScriptFilesPanel files() {
        return files;
    }

    GoalViewerPanel goals() {
        return goals;
    }

    BeliefPanel beliefs() {
        return beliefs;
    }

    JTabbedPane mainTabs() {
        return right;
    }

    /** The status line's text. */
    String statusText() {
        return status.getText();
    }

    // ------------------------------------------------------------------ menus

    private JMenuBar menus() {
        JMenuBar bar = new JMenuBar();
        int ctrl = InputEvent.CTRL_DOWN_MASK;
        JMenu file = new JMenu("File");
        file.setMnemonic(KeyEvent.VK_F);
        item(file, "New action\u2026", KeyStroke.getKeyStroke(KeyEvent.VK_N, ctrl), () -> commands.newAction(null));
        item(file, "New script file\u2026", null, () -> {
            Path dir = ws.roots().stream().filter(java.nio.file.Files::isDirectory).findFirst().orElse(Path.of("."));
            commands.newFile(dir);
        });
        item(file, "Open file\u2026", KeyStroke.getKeyStroke(KeyEvent.VK_O, ctrl), this::openFileDialog);
        item(file, "Add script folder\u2026", null, commands::addFolder);
        file.addSeparator();
        item(file, "Save", KeyStroke.getKeyStroke(KeyEvent.VK_S, ctrl), () -> commands.save(editor.current()));
        item(file, "Save as\u2026", KeyStroke.getKeyStroke(KeyEvent.VK_S, ctrl | InputEvent.SHIFT_DOWN_MASK),
                () -> commands.saveAs(editor.current()));
        // F5: Ctrl+Enter belongs to the text area (word completion)
        item(file, "Load into the Action Database", KeyStroke.getKeyStroke(KeyEvent.VK_F5, 0),
                () -> commands.loadBuffer(editor.current()));
        item(file, "Close tab", KeyStroke.getKeyStroke(KeyEvent.VK_W, ctrl), () -> commands.close(editor.current()));
        file.addSeparator();
        item(file, "Exit", KeyStroke.getKeyStroke(KeyEvent.VK_Q, ctrl), () -> dispatchEvent(
                new WindowEvent(this, WindowEvent.WINDOW_CLOSING)));
        bar.add(file);

        JMenu edit = new JMenu("Edit");
        edit.setMnemonic(KeyEvent.VK_E);
        item(edit, "Undo", KeyStroke.getKeyStroke(KeyEvent.VK_Z, ctrl), () -> {
            if (editor.current() != null) {
                editor.current().textArea().undoLastAction();
            }
        });
        item(edit, "Redo", KeyStroke.getKeyStroke(KeyEvent.VK_Y, ctrl), () -> {
            if (editor.current() != null) {
                editor.current().textArea().redoLastAction();
            }
        });
        edit.addSeparator();
        item(edit, "Find\u2026", KeyStroke.getKeyStroke(KeyEvent.VK_F, ctrl), editor::showFind);
        item(edit, "Go to line\u2026", KeyStroke.getKeyStroke(KeyEvent.VK_G, ctrl), this::goToLine);
        item(edit, "Toggle comment", KeyStroke.getKeyStroke(KeyEvent.VK_SLASH, ctrl), () -> {
            if (editor.current() != null) {
                new org.fife.ui.rsyntaxtextarea.RSyntaxTextAreaEditorKit.ToggleCommentAction().actionPerformed(
                        new java.awt.event.ActionEvent(editor.current().textArea(), java.awt.event.ActionEvent.ACTION_PERFORMED, "toggleComment"));
            }
        });
        item(edit, "Check now", KeyStroke.getKeyStroke(KeyEvent.VK_F7, 0), () -> {
            if (editor.current() != null) {
                editor.current().checkNow();
            }
        });
        bar.add(edit);

        JMenu act = new JMenu("Actions");
        act.setMnemonic(KeyEvent.VK_A);
        item(act, "Open definition", null, () -> first().ifPresent(commands::openEntry));
        item(act, "Duplicate", KeyStroke.getKeyStroke(KeyEvent.VK_D, ctrl | InputEvent.SHIFT_DOWN_MASK),
                () -> first().ifPresent(commands::duplicate));
        item(act, "Export selected to a new file\u2026", KeyStroke.getKeyStroke(KeyEvent.VK_E,
                ctrl | InputEvent.SHIFT_DOWN_MASK), () -> commands.export(actions.selectedEntries()));
        item(act, "Remove selected from the Action Database", null,
                () -> commands.removeEntries(actions.selectedEntries()));
        item(act, "Delete from its file\u2026", null, () -> first().ifPresent(commands::deleteFromFile));
        act.addSeparator();
        item(act, "Reload every loaded file", null, this::reloadAll);
        bar.add(act);

        JMenu view = new JMenu("View");
        view.setMnemonic(KeyEvent.VK_V);
        item(view, "Editor", KeyStroke.getKeyStroke(KeyEvent.VK_1, ctrl), () -> right.setSelectedIndex(0));
        item(view, "Goals", KeyStroke.getKeyStroke(KeyEvent.VK_2, ctrl), () -> {
            right.setSelectedIndex(1);
            goals.goalField().requestFocusInWindow();
        });
        item(view, "Beliefs", KeyStroke.getKeyStroke(KeyEvent.VK_3, ctrl), () -> {
            right.setSelectedIndex(2);
            beliefs.queryField().requestFocusInWindow();
        });
        item(view, "Filter actions", KeyStroke.getKeyStroke(KeyEvent.VK_F, ctrl | InputEvent.SHIFT_DOWN_MASK),
                actions::focusFilter);
        bar.add(view);
        return bar;
    }

    private static JMenuItem item(JMenu menu, String text, KeyStroke key, Runnable r) {
        JMenuItem i = new JMenuItem(text);
        if (key != null) {
            i.setAccelerator(key);
        }
        i.addActionListener(e -> r.run());
        menu.add(i);
        return i;
    }

    private java.util.Optional<ActionEntry> first() {
        List<ActionEntry> sel = actions.selectedEntries();
        return sel.isEmpty() ? java.util.Optional.empty() : java.util.Optional.of(sel.get(0));
    }

    private void openFileDialog() {
        Path f = dialogs.openFile(this, "Open a script file", ws.roots().isEmpty() ? null : ws.roots().get(0), false);
        if (f == null) {
            return;
        }
        if (files.model().nodeOf(f) == null && ws.addRoot(f)) {
            filesChanged();
        }
        right.setSelectedIndex(0);
        commands.openFile(f, true);
        files.reveal(f);
    }

    private void goToLine() {
        ScriptTab t = editor.current();
        if (t == null) {
            return;
        }
        String s = dialogs.input(this, "Go to line", "Line number:", String.valueOf(t.caretLineColumn()[0]));
        if (s != null) {
            try {
                t.goTo(Integer.parseInt(s.strip()), 1);
            } catch (NumberFormatException e) {
                say("Not a line number: " + s);
            }
        }
    }

    private void reloadAll() {
        List<Path> loaded = files.model().files().stream().filter(ws::isLoaded).toList();
        commands.loadAll(loaded);
    }

    // ------------------------------------------------------------------ updates

    private void databaseChanged(List<DbEvent> batch) {
        for (DbEvent e : batch) {
            if (e.added()) {
                actions.model().entryAdded(e.entry());
            } else {
                actions.model().entryRemoved(e.entry());
            }
        }
        files.tree().repaint(); // loaded files are shown bold
        updateCounts();
    }

    private void filesChanged() {
        files.refresh();
    }

    private void editorChanged() {
        ScriptTab t = editor.current();
        if (t == null) {
            position.setText(" ");
            return;
        }
        int[] lc = t.caretLineColumn();
        position.setText("Ln " + lc[0] + ", Col " + lc[1]);
        if (t.getClientProperty("caretListener") == null) {
            t.putClientProperty("caretListener", Boolean.TRUE);
            t.textArea().addCaretListener(e -> {
                if (editor.current() == t) {
                    int[] p = t.caretLineColumn();
                    position.setText("Ln " + p[0] + ", Col " + p[1]);
                }
            });
        }
    }

    private void updateCounts() {
        List<ActionEntry> all = gm.getActionDatabase().getEntries();
        long primitives = all.stream().filter(ActionEntry::isPrimitive).count();
        counts.setText((all.size() - primitives) + " scripts \u00b7 " + primitives + " primitives");
    }

    /** Shows a line in the status bar. */
    void say(String text) {
        status.setText(text);
        status.setToolTipText(text);
    }

    /**
     * A short label for a script file's group: its path inside the script folder holding it
     * ({@code demo/robot.asl}), else a short form of its path.
     */
    private String fileLabel(String source) {
        try {
            Path abs = Path.of(source).toAbsolutePath().normalize();
            for (Path root : ws.roots()) {
                Path r = root.toAbsolutePath().normalize();
                if (abs.startsWith(r) && !abs.equals(r) && r.getFileName() != null) {
                    return r.getFileName().resolve(r.relativize(abs)).toString();
                }
            }
            return shortPath(Path.of(source));
        } catch (RuntimeException e) {
            return source;
        }
    }

    /**
     * A path as the user can read it: as given when relative, relative to the working folder when
     * inside it, else its last two names after an ellipsis.
     */
    static String shortPath(Path p) {
        if (!p.isAbsolute()) {
            return p.toString();
        }
        Path abs = p.normalize();
        Path cwd = Path.of("").toAbsolutePath().normalize();
        if (abs.startsWith(cwd) && !abs.equals(cwd)) {
            return cwd.relativize(abs).toString();
        }
        int n = abs.getNameCount();
        return n <= 2 ? abs.toString() : "\u2026/" + abs.subpath(n - 2, n);
    }

    /** Closes the window at once, without asking about unsaved changes. */
    void closeNow() {
        dispose();
        cleanUp(); // windowClosed does not come for a window that was never shown
    }

    private void cleanUp() {
        if (cleanedUp) {
            return;
        }
        cleanedUp = true;
        goals.dispose();
        beliefs.dispose();
        dbEvents.close();
        gm.getActionDatabase().removeListener(dbListener);
        onClosed.run();
    }
}
