package io.goalmanager.editor;

import io.goalmanager.execution.ContextRecord;

import javax.swing.tree.DefaultMutableTreeNode;
import javax.swing.tree.DefaultTreeModel;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;

/**
 * A goal's context tree (the actions it called, with their statuses) as a Swing tree model.
 * {@link #refresh()} brings it up to date with the running goal: new steps are inserted, steps
 * the record dropped (it keeps the newest ones) are removed, and every node is repainted for its
 * status, so a view keeps what the user expanded. Belongs to the event dispatch thread.
 */
final class ContextTreeModel extends DefaultTreeModel {
    private final ContextRecord record;

    /** @param record the goal's root record, or null for an empty tree */
    ContextTreeModel(ContextRecord record) {
        super(new DefaultMutableTreeNode(record));
        this.record = record;
        if (record != null) {
            refresh();
        }
    }

    /** The root record shown, or null. */
    ContextRecord record() {
        return record;
    }

    /** Syncs the tree with the records now. */
    void refresh() {
        if (record != null) {
            sync((DefaultMutableTreeNode) getRoot());
        }
    }

    private void sync(DefaultMutableTreeNode node) {
        ContextRecord rec = (ContextRecord) node.getUserObject();
        List<ContextRecord> now = rec.getChildren();
        Map<ContextRecord, Boolean> present = new IdentityHashMap<>();
        for (ContextRecord c : now) {
            present.put(c, Boolean.TRUE);
        }
        for (int i = node.getChildCount() - 1; i >= 0; i--) {
            DefaultMutableTreeNode c = (DefaultMutableTreeNode) node.getChildAt(i);
            if (!present.containsKey((ContextRecord) c.getUserObject())) {
                removeNodeFromParent(c);
            }
        }
        // children only grow at the end (the oldest are dropped first), so the kept ones are a prefix
        for (int i = node.getChildCount(); i < now.size(); i++) {
            insertNodeInto(new DefaultMutableTreeNode(now.get(i)), node, i);
        }
        nodeChanged(node);
        for (int i = 0; i < node.getChildCount(); i++) {
            sync((DefaultMutableTreeNode) node.getChildAt(i));
        }
    }

    /** The record of a tree node, or null. */
    static ContextRecord recordOf(Object node) {
        if (node instanceof DefaultMutableTreeNode
                && ((DefaultMutableTreeNode) node).getUserObject() instanceof ContextRecord) {
            return (ContextRecord) ((DefaultMutableTreeNode) node).getUserObject();
        }
        return null;
    }

    /** How the goal at the root reads: {@code goal 3 tidyUp(self)  SUCCEEDED  1.20 s  [fail condition]}. */
    static String goalLabel(io.goalmanager.goal.GoalInfo g, long now) {
        StringBuilder sb = new StringBuilder("goal ").append(g.id()).append("  ").append(g.goal()).append("   ")
                .append(g.status());
        if (g.started() != 0) {
            long end = g.ended() != 0 ? g.ended() : now;
            sb.append("   ").append(String.format(java.util.Locale.ROOT, "%.2f s", Math.max(0, end - g.started()) / 1000.0));
        }
        if (g.failCondition() != null) {
            sb.append("   ").append(g.failCondition());
        }
        return sb.toString();
    }

    /** How a step reads in the tree: {@code walk(self,kitchen)  SUCCESS  0.12 s  [fail condition]}. */
    static String label(ContextRecord r, long now) {
        StringBuilder sb = new StringBuilder(r.getText()).append("   ").append(r.getStatus());
        long end = r.getEnded() != 0 ? r.getEnded() : now;
        sb.append("   ").append(String.format(java.util.Locale.ROOT, "%.2f s", Math.max(0, end - r.getStarted()) / 1000.0));
        if (r.getFailCondition() != null) {
            sb.append("   ").append(r.getFailCondition());
        }
        if (r.getDroppedChildren() > 0) {
            sb.append("   (").append(r.getDroppedChildren()).append(" earlier steps not kept)");
        }
        return sb.toString();
    }
}
