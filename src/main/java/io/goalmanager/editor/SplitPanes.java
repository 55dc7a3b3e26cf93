package io.goalmanager.editor;

import javax.swing.JSplitPane;
import java.awt.Component;
import java.awt.event.HierarchyEvent;
import java.awt.event.HierarchyListener;

/** Split panes that open with their divider at a proportion of their size (Swing can only do that once shown). */
final class SplitPanes {
    private SplitPanes() {
    }

    /** A split pane that puts its divider at {@code location} (0..1) the first time it is shown. */
    static JSplitPane of(int orientation, Component first, Component second, double location) {
        JSplitPane s = new JSplitPane(orientation, first, second);
        s.setResizeWeight(location);
        s.setBorder(null);
        s.addHierarchyListener(new HierarchyListener() {
            @Override
            public void hierarchyChanged(HierarchyEvent e) {
                if ((e.getChangeFlags() & HierarchyEvent.SHOWING_CHANGED) != 0 && s.isShowing()) {
                    s.removeHierarchyListener(this);
                    s.setDividerLocation(location); // sized by now: the proportion can be applied
                }
            }
        });
        return s;
    }
}
