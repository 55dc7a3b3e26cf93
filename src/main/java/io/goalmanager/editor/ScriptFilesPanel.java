package io.goalmanager.editor;

import io.goalmanager.asl.LoadResult;

import javax.swing.BorderFactory;
import javax.swing.Icon;
import javax.swing.JLabel;
import javax.swing.JMenuItem;
import javax.swing.JPanel;
import javax.swing.JPopupMenu;
import javax.swing.JScrollPane;
import javax.swing.JTree;
import javax.swing.ToolTipManager;
import javax.swing.tree.DefaultMutableTreeNode;
import javax.swing.tree.DefaultTreeCellRenderer;
import javax.swing.tree.TreePath;
import java.awt.BorderLayout;
import java.awt.Component;
import java.awt.Font;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Enumeration;
import java.util.HashSet;
import java.util.List;
import java.util.Set;

/**
 * The bottom-left tree of script files under the {@code -dbfile} folders (and the single files).
 * Double-clicking a file opens it and loads it into the Action Database. A file in the database
 * is shown in bold, one whose last load failed in red. The context menu loads, removes, creates
 * files and adds folders.
 */
final class ScriptFilesPanel extends JPanel {
    private final ScriptFileTreeModel model = new ScriptFileTreeModel();
    private final JTree tree = new JTree(model);
    private final ScriptCommands commands;
    private final EditorWorkspace ws;

    ScriptFilesPanel(ScriptCommands commands) {
        super(new BorderLayout());
        this.commands = commands;
        this.ws = commands.workspace();
        tree.setName("scriptTree");
        tree.setRootVisible(false);
        tree.setShowsRootHandles(true);
        tree.setCellRenderer(new Renderer());
        ToolTipManager.sharedInstance().registerComponent(tree);
        JLabel title = new JLabel("Script files");
        title.setFont(title.getFont().deriveFont(Font.BOLD));
        title.setBorder(BorderFactory.createEmptyBorder(4, 6, 2, 6));
        add(title, BorderLayout.PAGE_START);
        add(new JScrollPane(tree), BorderLayout.CENTER);
        tree.addMouseListener(new MouseAdapter() {
            @Override
            public void mouseClicked(MouseEvent e) {
                if (e.getClickCount() == 2 && e.getButton() == MouseEvent.BUTTON1) {
                    ScriptFileTreeModel.FileItem it = itemAt(e);
                    if (it != null && !it.directory()) {
                        commands.openFile(it.path(), true);
                    }
                }
            }

            @Override
            public void mousePressed(MouseEvent e) {
                popup(e);
            }

            @Override
            public void mouseReleased(MouseEvent e) {
                popup(e);
            }
        });
        refresh();
    }

    JTree tree() {
        return tree;
    }

    ScriptFileTreeModel model() {
        return model;
    }

    /** Scans the roots again, keeping expanded folders open (all roots open the first time). */
    void refresh() {
        Set<Path> open = new HashSet<>();
        boolean first = model.getChildCount(model.getRoot()) == 0;
        Enumeration<TreePath> e = tree.getExpandedDescendants(new TreePath(model.getRoot()));
        while (e != null && e.hasMoreElements()) {
            ScriptFileTreeModel.FileItem it = ScriptFileTreeModel.item(e.nextElement().getLastPathComponent());
            if (it != null) {
                open.add(it.path());
            }
        }
        model.refresh(ws.roots());
        boolean small = model.files().size() <= 200;
        Enumeration<?> all = ((DefaultMutableTreeNode) model.getRoot()).preorderEnumeration();
        List<TreePath> expand = new ArrayList<>();
        while (all.hasMoreElements()) {
            DefaultMutableTreeNode n = (DefaultMutableTreeNode) all.nextElement();
            ScriptFileTreeModel.FileItem it = ScriptFileTreeModel.item(n);
            // the first time every folder opens (unless there are very many files)
            if (it != null && it.directory() && (open.contains(it.path()) || (first && (it.root() || small)))) {
                expand.add(new TreePath(n.getPath()));
            }
        }
        for (TreePath p : expand) {
            tree.expandPath(p);
        }
    }

    /** Shows and selects a file's node. */
    void reveal(Path file) {
        DefaultMutableTreeNode n = model.nodeOf(file);
        if (n != null) {
            TreePath p = new TreePath(n.getPath());
            tree.setSelectionPath(p);
            tree.scrollPathToVisible(p);
        }
    }

    private ScriptFileTreeModel.FileItem itemAt(MouseEvent e) {
        TreePath p = tree.getPathForLocation(e.getX(), e.getY());
        return p == null ? null : ScriptFileTreeModel.item(p.getLastPathComponent());
    }

    private void popup(MouseEvent e) {
        if (!e.isPopupTrigger()) {
            return;
        }
        TreePath p = tree.getPathForLocation(e.getX(), e.getY());
        if (p != null) {
            tree.setSelectionPath(p);
        }
        menu(p).show(tree, e.getX(), e.getY());
    }

    /** The context menu for the node at {@code p} (null: empty space). */
    JPopupMenu menu(TreePath p) {
        JPopupMenu m = new JPopupMenu();
        DefaultMutableTreeNode node = p == null ? null : (DefaultMutableTreeNode) p.getLastPathComponent();
        ScriptFileTreeModel.FileItem it = ScriptFileTreeModel.item(node);
        if (it != null && !it.directory()) {
            Path f = it.path();
            item(m, "Open", () -> commands.openFile(f, false));
            item(m, ws.isLoaded(f) ? "Reload into the Action Database" : "Load into the Action Database",
                    () -> commands.loadFile(f));
            item(m, "Remove from the Action Database", () -> commands.unloadFile(f)).setEnabled(ws.isLoaded(f));
            item(m, "New action in this file\u2026", () -> commands.newAction(f));
            m.addSeparator();
        }
        if (it != null && it.directory()) {
            Path d = it.path();
            List<Path> files = filesUnder(node);
            item(m, "New script file\u2026", () -> commands.newFile(d));
            item(m, "Load all " + files.size() + " files into the Action Database", () -> commands.loadAll(files))
                    .setEnabled(!files.isEmpty());
            m.addSeparator();
        }
        item(m, "Add script folder\u2026", () -> {
            commands.addFolder();
        });
        item(m, "Refresh", this::refresh);
        return m;
    }

    private static List<Path> filesUnder(DefaultMutableTreeNode node) {
        List<Path> out = new ArrayList<>();
        Enumeration<?> e = node.preorderEnumeration();
        while (e.hasMoreElements()) {
            ScriptFileTreeModel.FileItem it = ScriptFileTreeModel.item(e.nextElement());
            if (it != null && !it.directory()) {
                out.add(it.path());
            }
        }
        return out;
    }

    private static JMenuItem item(JPopupMenu m, String text, Runnable r) {
        JMenuItem i = new JMenuItem(text);
        i.addActionListener(e -> r.run());
        m.add(i);
        return i;
    }

    /** Folder and file icons; loaded files bold, files that failed to load red. */
    private final class Renderer extends DefaultTreeCellRenderer {
        private final Icon folder = EditorLook.folder();
        private final Icon loaded = EditorLook.file(EditorLook.BLUE);
        private final Icon notLoaded = EditorLook.file(EditorLook.GREY);
        private final Icon failed = EditorLook.file(EditorLook.RED);

        @Override
        public Component getTreeCellRendererComponent(JTree t, Object value, boolean sel, boolean expanded,
                                                      boolean leaf, int row, boolean focus) {
            super.getTreeCellRendererComponent(t, value, sel, expanded, leaf, row, focus);
            ScriptFileTreeModel.FileItem it = ScriptFileTreeModel.item(value);
            if (it == null) {
                return this;
            }
            setFont(t.getFont());
            if (it.directory()) {
                setIcon(folder);
                setToolTipText(it.path().toString());
                return this;
            }
            boolean in = ws.isLoaded(it.path());
            LoadResult last = ws.lastResult(it.path());
            boolean error = last != null && !last.ok();
            setIcon(error ? failed : in ? loaded : notLoaded);
            setFont(t.getFont().deriveFont(in ? Font.BOLD : Font.PLAIN));
            if (error && !sel) {
                setForeground(EditorLook.RED);
            }
            setToolTipText(it.path() + (error ? " \u2014 did not load: " + last.errors().get(0).message()
                    : in ? " \u2014 in the Action Database" : " \u2014 not loaded (double-click to open and load)"));
            return this;
        }
    }
}
