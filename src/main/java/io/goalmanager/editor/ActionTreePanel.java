package io.goalmanager.editor;

import io.goalmanager.db.ActionEntry;
import io.goalmanager.db.ScriptEntry;

import javax.swing.AbstractAction;
import javax.swing.BorderFactory;
import javax.swing.Icon;
import javax.swing.JComponent;
import javax.swing.JLabel;
import javax.swing.JMenuItem;
import javax.swing.JPanel;
import javax.swing.JPopupMenu;
import javax.swing.JScrollPane;
import javax.swing.JTextField;
import javax.swing.JTree;
import javax.swing.KeyStroke;
import javax.swing.ToolTipManager;
import javax.swing.event.DocumentEvent;
import javax.swing.event.DocumentListener;
import javax.swing.event.TreeExpansionEvent;
import javax.swing.event.TreeExpansionListener;
import javax.swing.event.TreeModelEvent;
import javax.swing.event.TreeModelListener;
import javax.swing.tree.DefaultMutableTreeNode;
import javax.swing.tree.DefaultTreeCellRenderer;
import javax.swing.tree.TreePath;
import javax.swing.tree.TreeSelectionModel;
import java.awt.BorderLayout;
import java.awt.Component;
import java.awt.Font;
import java.awt.event.ActionEvent;
import java.awt.event.KeyEvent;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Optional;
import java.util.Set;

/**
 * The top-left tree of the Action Database: actions grouped by source, a filter field above.
 * Double-click (or Enter) opens an action's definition or a file group's file; the context menu
 * opens, duplicates, exports, removes and deletes; Delete removes the selected actions from the
 * database. What the user expanded stays expanded when a file is reloaded.
 */
final class ActionTreePanel extends JPanel {
    private final ActionTreeModel model;
    private final JTree tree;
    private final ScriptCommands commands;
    private final JTextField filter = new JTextField();
    // keys of expanded nodes, so that nodes re-inserted by a reload open again
    private final Set<String> expanded = new HashSet<>();

    ActionTreePanel(ActionTreeModel model, ScriptCommands commands) {
        super(new BorderLayout());
        this.model = model;
        this.commands = commands;
        tree = new JTree(model);
        tree.setName("actionTree");
        tree.setRootVisible(false);
        tree.setShowsRootHandles(true);
        tree.setRowHeight(0);
        tree.getSelectionModel().setSelectionMode(TreeSelectionModel.DISCONTIGUOUS_TREE_SELECTION);
        tree.setCellRenderer(new Renderer());
        ToolTipManager.sharedInstance().registerComponent(tree);

        JLabel title = new JLabel("Action Database");
        title.setFont(title.getFont().deriveFont(Font.BOLD));
        title.setBorder(BorderFactory.createEmptyBorder(4, 6, 2, 6));
        filter.setName("actionFilter");
        filter.setToolTipText("Show only actions whose name or file holds this text");
        filter.putClientProperty("JTextField.placeholderText", "Filter actions");
        filter.getDocument().addDocumentListener(new DocumentListener() {
            @Override
            public void insertUpdate(DocumentEvent e) {
                applyFilter();
            }

            @Override
            public void removeUpdate(DocumentEvent e) {
                applyFilter();
            }

            @Override
            public void changedUpdate(DocumentEvent e) {
            }
        });
        JPanel top = new JPanel(new BorderLayout(4, 0));
        top.setBorder(BorderFactory.createEmptyBorder(0, 0, 3, 3));
        top.add(title, BorderLayout.PAGE_START);
        JLabel filterLabel = new JLabel("Filter:");
        filterLabel.setBorder(BorderFactory.createEmptyBorder(0, 6, 0, 0));
        top.add(filterLabel, BorderLayout.LINE_START);
        top.add(filter, BorderLayout.CENTER);
        add(top, BorderLayout.PAGE_START);
        add(new JScrollPane(tree), BorderLayout.CENTER);

        tree.addTreeExpansionListener(new TreeExpansionListener() {
            @Override
            public void treeExpanded(TreeExpansionEvent e) {
                expanded.add(key(e.getPath()));
            }

            @Override
            public void treeCollapsed(TreeExpansionEvent e) {
                expanded.remove(key(e.getPath()));
            }
        });
        model.addTreeModelListener(new TreeModelListener() {
            @Override
            public void treeNodesInserted(TreeModelEvent e) {
                for (Object child : e.getChildren()) {
                    reopen(e.getTreePath().pathByAddingChild(child));
                }
            }

            @Override
            public void treeStructureChanged(TreeModelEvent e) {
                reopen(new TreePath(model.getRoot()));
            }

            @Override
            public void treeNodesChanged(TreeModelEvent e) {
            }

            @Override
            public void treeNodesRemoved(TreeModelEvent e) {
            }
        });
        tree.addMouseListener(new MouseAdapter() {
            @Override
            public void mouseClicked(MouseEvent e) {
                if (e.getClickCount() == 2 && !e.isPopupTrigger() && e.getButton() == MouseEvent.BUTTON1) {
                    TreePath p = tree.getPathForLocation(e.getX(), e.getY());
                    if (p != null) {
                        open(p);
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
        key(KeyEvent.VK_ENTER, "open", () -> {
            TreePath p = tree.getSelectionPath();
            if (p != null) {
                open(p);
            }
        });
        key(KeyEvent.VK_DELETE, "remove", () -> {
            List<ActionEntry> sel = selectedEntries();
            if (!sel.isEmpty()) {
                commands.removeEntries(sel);
            }
        });
    }

    private void key(int code, String name, Runnable r) {
        tree.getInputMap(JComponent.WHEN_FOCUSED).put(KeyStroke.getKeyStroke(code, 0), name);
        tree.getActionMap().put(name, new AbstractAction() {
            @Override
            public void actionPerformed(ActionEvent e) {
                r.run();
            }
        });
    }

    JTree tree() {
        return tree;
    }

    ActionTreeModel model() {
        return model;
    }

    /** Puts the keyboard focus in the filter field. */
    void focusFilter() {
        filter.requestFocusInWindow();
        filter.selectAll();
    }

    private void applyFilter() {
        model.setFilter(filter.getText());
        if (!model.getFilter().isEmpty()) {
            for (DefaultMutableTreeNode g : model.groupNodes()) {
                tree.expandPath(new TreePath(g.getPath()));
            }
        }
    }

    /** Shows and selects an entry's node. */
    void reveal(ActionEntry e) {
        DefaultMutableTreeNode n = model.nodeOf(e);
        if (n != null) {
            TreePath p = new TreePath(n.getPath());
            tree.expandPath(p.getParentPath());
            tree.setSelectionPath(p);
            tree.scrollPathToVisible(p);
        }
    }

    /** The entries of the selected nodes (a group gives all its entries), without repeats. */
    List<ActionEntry> selectedEntries() {
        Set<ActionEntry> out = new LinkedHashSet<>();
        TreePath[] paths = tree.getSelectionPaths();
        if (paths != null) {
            for (TreePath p : paths) {
                DefaultMutableTreeNode n = (DefaultMutableTreeNode) p.getLastPathComponent();
                ActionTreeModel.Item it = ActionTreeModel.item(n);
                if (it == null) {
                    continue;
                }
                if (it.kind().isGroup()) {
                    out.addAll(ActionTreeModel.entriesOf(n));
                } else if (it.entry() != null) {
                    out.add(it.entry());
                }
            }
        }
        return new ArrayList<>(out);
    }

    private void open(TreePath p) {
        ActionTreeModel.Item it = ActionTreeModel.item(p.getLastPathComponent());
        if (it == null) {
            return;
        }
        if (it.entry() != null) {
            commands.openEntry(it.entry());
        } else if (it.kind() == ActionTreeModel.Kind.FILE) {
            EditorWorkspace.fileOfSource(it.source()).ifPresent(f -> commands.openFile(f, false));
        }
    }

    private void popup(MouseEvent e) {
        if (!e.isPopupTrigger()) {
            return;
        }
        TreePath p = tree.getPathForLocation(e.getX(), e.getY());
        if (p != null && !tree.isPathSelected(p)) {
            tree.setSelectionPath(p);
        }
        menu(p).show(tree, e.getX(), e.getY());
    }

    /** The context menu for the node at {@code p} (null: empty space) and the selection. */
    JPopupMenu menu(TreePath p) {
        JPopupMenu m = new JPopupMenu();
        ActionTreeModel.Item it = p == null ? null : ActionTreeModel.item(p.getLastPathComponent());
        List<ActionEntry> sel = selectedEntries();
        if (it != null && it.entry() != null) {
            ActionEntry e = it.entry();
            item(m, "Open definition", () -> commands.openEntry(e));
            item(m, "Duplicate", () -> commands.duplicate(e)).setEnabled(e instanceof ScriptEntry);
            m.addSeparator();
        }
        if (it != null && it.kind().isGroup()) {
            Optional<Path> file = EditorWorkspace.fileOfSource(it.source());
            if (file.isPresent()) {
                item(m, "Open file", () -> commands.openFile(file.get(), false));
                item(m, "Reload file into the Action Database", () -> commands.loadFile(file.get()));
                item(m, "New action in this file\u2026", () -> commands.newAction(file.get()));
                m.addSeparator();
            }
        }
        if (!sel.isEmpty()) {
            String n = sel.size() == 1 ? sel.get(0).getName() : sel.size() + " actions";
            item(m, "Export " + n + " to a new file\u2026", () -> commands.export(sel));
            item(m, "Remove " + n + " from the Action Database", () -> commands.removeEntries(sel));
        }
        if (it != null && it.entry() != null && commands.workspace().fileOf(it.entry()).isPresent()) {
            ActionEntry e = it.entry();
            item(m, "Delete " + e.getName() + " from its file\u2026", () -> commands.deleteFromFile(e));
        }
        if (m.getComponentCount() > 0) {
            m.addSeparator();
        }
        item(m, "New action\u2026", () -> commands.newAction(null));
        return m;
    }

    private static JMenuItem item(JPopupMenu m, String text, Runnable r) {
        JMenuItem i = new JMenuItem(text);
        i.addActionListener(e -> r.run());
        m.add(i);
        return i;
    }

    private void reopen(TreePath p) {
        if (expanded.contains(key(p))) {
            tree.expandPath(p);
        }
        Object node = p.getLastPathComponent();
        for (int i = 0; i < model.getChildCount(node); i++) {
            Object c = model.getChild(node, i);
            if (!model.isLeaf(c)) {
                reopen(p.pathByAddingChild(c));
            }
        }
    }

    /** A key for a node that survives a reload: the texts of its path below the root. */
    private static String key(TreePath p) {
        StringBuilder sb = new StringBuilder();
        for (Object o : p.getPath()) {
            ActionTreeModel.Item it = ActionTreeModel.item(o);
            sb.append(it == null ? "" : it.kind().isGroup() ? it.source() : it.text()).append('\u0000');
        }
        return sb.toString();
    }

    /** Icons and tooltips by node kind. */
    private static final class Renderer extends DefaultTreeCellRenderer {
        private static final Icon FILE = EditorLook.file(EditorLook.BLUE);
        private static final Icon TEXT = EditorLook.file(EditorLook.GREY);
        private static final Icon COMPONENT = EditorLook.badge("J", EditorLook.BROWN);
        private static final Icon SCRIPT = EditorLook.badge("A", EditorLook.BLUE);
        private static final Icon PRIMITIVE = EditorLook.badge("P", EditorLook.PURPLE);
        private static final Icon ROLES = EditorLook.badge("R", EditorLook.TEAL);
        private static final Icon CONDITIONS = EditorLook.badge("C", EditorLook.ORANGE);
        private static final Icon EFFECTS = EditorLook.badge("E", EditorLook.GREEN);
        private static final Icon LOCKS = EditorLook.badge("L", EditorLook.GREY);
        private static final Icon OBSERVES = EditorLook.badge("O", EditorLook.TEAL);
        private static final Icon INFO = EditorLook.badge("i", EditorLook.GREY);
        private static final Icon LEAF = EditorLook.dot(new java.awt.Color(0x90a4ae));

        @Override
        public Component getTreeCellRendererComponent(JTree tree, Object value, boolean sel, boolean expanded,
                                                      boolean leaf, int row, boolean focus) {
            super.getTreeCellRendererComponent(tree, value, sel, expanded, leaf, row, focus);
            ActionTreeModel.Item it = ActionTreeModel.item(value);
            if (it == null) {
                return this;
            }
            setToolTipText(it.tooltip());
            setFont(tree.getFont().deriveFont(it.kind().isGroup() ? Font.BOLD : Font.PLAIN));
            setIcon(icon(it.kind()));
            return this;
        }

        private static Icon icon(ActionTreeModel.Kind k) {
            switch (k) {
                case FILE:
                    return FILE;
                case TEXT:
                    return TEXT;
                case COMPONENT:
                    return COMPONENT;
                case SCRIPT:
                    return SCRIPT;
                case PRIMITIVE:
                    return PRIMITIVE;
                case ROLES:
                    return ROLES;
                case CONDITIONS:
                    return CONDITIONS;
                case EFFECTS:
                    return EFFECTS;
                case LOCKS:
                    return LOCKS;
                case OBSERVES:
                    return OBSERVES;
                case DESCRIPTION:
                case SETTINGS:
                    return INFO;
                default:
                    return LEAF;
            }
        }
    }
}
