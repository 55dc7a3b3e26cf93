package io.goalmanager.editor;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.db.ActionEntry;
import io.goalmanager.db.DatabaseListener;

import javax.swing.tree.DefaultMutableTreeNode;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * The editor's action tree model, kept up to date with a Goal Manager's database as the editor
 * keeps it (entries added and removed one at a time), without a window: for tests in other
 * packages (remote components coming and going).
 */
public final class ActionTreeProbe implements DatabaseListener, AutoCloseable {
    private final GoalManagerImpl gm;
    private final ActionTreeModel model = new ActionTreeModel(s -> Path.of(s).getFileName().toString());

    private ActionTreeProbe(GoalManagerImpl gm) {
        this.gm = gm;
    }

    /** A model of {@code gm}'s database now, following its changes until {@link #close()}. */
    public static ActionTreeProbe follow(GoalManagerImpl gm) {
        ActionTreeProbe p = new ActionTreeProbe(gm);
        synchronized (p) {
            gm.getActionDatabase().addListener(p);
            p.model.setEntries(gm.getActionDatabase().getEntries());
        }
        return p;
    }

    @Override
    public synchronized void entryAdded(ActionEntry entry) {
        model.entryAdded(entry);
    }

    @Override
    public synchronized void entryRemoved(ActionEntry entry) {
        model.entryRemoved(entry);
    }

    /** The labels of the groups (sources), in display order. */
    public synchronized List<String> groups() {
        List<String> out = new ArrayList<>();
        for (DefaultMutableTreeNode g : model.groupNodes()) {
            out.add(g.toString());
        }
        return out;
    }

    /** The action labels under the group of {@code source} ({@code pickUp(?object)}), empty when there is none. */
    public synchronized List<String> actions(String source) {
        List<String> out = new ArrayList<>();
        DefaultMutableTreeNode g = model.groupOf(source);
        for (int i = 0; g != null && i < g.getChildCount(); i++) {
            out.add(g.getChildAt(i).toString());
        }
        return out;
    }

    /** The labels of the details under the action node of {@code entry} (roles, conditions, effects, ...), flattened. */
    public synchronized List<String> details(ActionEntry entry) {
        List<String> out = new ArrayList<>();
        DefaultMutableTreeNode n = model.nodeOf(entry);
        if (n != null) {
            collect(n, out);
        }
        return out;
    }

    /** True when the node of {@code entry} is shown as a primitive. */
    public synchronized boolean isPrimitive(ActionEntry entry) {
        DefaultMutableTreeNode n = model.nodeOf(entry);
        return n != null && ActionTreeModel.item(n).kind() == ActionTreeModel.Kind.PRIMITIVE;
    }

    private static void collect(DefaultMutableTreeNode n, List<String> out) {
        for (int i = 0; i < n.getChildCount(); i++) {
            DefaultMutableTreeNode c = (DefaultMutableTreeNode) n.getChildAt(i);
            out.add(c.toString());
            collect(c, out);
        }
    }

    @Override
    public void close() {
        gm.getActionDatabase().removeListener(this);
    }
}
