package io.goalmanager.editor;

import io.goalmanager.goal.GoalInfo;

import javax.swing.table.AbstractTableModel;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.function.LongSupplier;

/**
 * The goals of the Goal Manager as table rows (id, goal, actor, status, action status, fail
 * condition, time), in id order, kept up to date from {@link GoalInfo} events. A terminal status
 * is never replaced by an older, non-terminal snapshot that arrives late.
 *
 * <p>Belongs to the event dispatch thread.
 */
final class GoalTableModel extends AbstractTableModel {
    static final int ID = 0;
    static final int GOAL = 1;
    static final int ACTOR = 2;
    static final int STATUS = 3;
    static final int ACTION_STATUS = 4;
    static final int FAIL_CONDITION = 5;
    static final int TIME = 6;
    private static final String[] COLUMNS = {"Id", "Goal", "Actor", "Status", "Action status", "Fail condition", "Time"};

    private final List<GoalInfo> rows = new ArrayList<>();
    private final Map<Long, Integer> rowOfId = new HashMap<>();
    private final LongSupplier clock;

    /** @param clock the current time in epoch milliseconds (for the time of running goals) */
    GoalTableModel(LongSupplier clock) {
        this.clock = clock;
    }

    /** Applies one snapshot: updates the goal's row, or adds it in id order. */
    void apply(GoalInfo g) {
        Integer row = rowOfId.get(g.id());
        if (row != null) {
            GoalInfo old = rows.get(row);
            if (old.status().isTerminated() && !g.status().isTerminated()) {
                return; // a late event from before the end
            }
            rows.set(row, g);
            fireTableRowsUpdated(row, row);
            return;
        }
        int at = rows.size();
        while (at > 0 && rows.get(at - 1).id() > g.id()) {
            at--;
        }
        rows.add(at, g);
        if (at != rows.size() - 1) {
            reindex();
        } else {
            rowOfId.put(g.id(), at);
        }
        fireTableRowsInserted(at, at);
    }

    /** Applies several snapshots in order. */
    void applyAll(List<GoalInfo> infos) {
        for (GoalInfo g : infos) {
            apply(g);
        }
    }

    private void reindex() {
        rowOfId.clear();
        for (int i = 0; i < rows.size(); i++) {
            rowOfId.put(rows.get(i).id(), i);
        }
    }

    /** The goal shown in a row. */
    GoalInfo goalAt(int row) {
        return rows.get(row);
    }

    /** The row of a goal, or -1. */
    int rowOf(long id) {
        Integer r = rowOfId.get(id);
        return r == null ? -1 : r;
    }

    /** The goals shown, in id order. */
    List<GoalInfo> goals() {
        return new ArrayList<>(rows);
    }

    /** The ids of the goals not yet terminal. */
    List<Long> runningIds() {
        List<Long> out = new ArrayList<>();
        for (GoalInfo g : rows) {
            if (!g.status().isTerminated()) {
                out.add(g.id());
            }
        }
        return out;
    }

    /** Repaints the time column of running goals. */
    void tick() {
        for (int i = 0; i < rows.size(); i++) {
            if (!rows.get(i).status().isTerminated()) {
                fireTableCellUpdated(i, TIME);
            }
        }
    }

    @Override
    public int getRowCount() {
        return rows.size();
    }

    @Override
    public int getColumnCount() {
        return COLUMNS.length;
    }

    @Override
    public String getColumnName(int column) {
        return COLUMNS[column];
    }

    @Override
    public Class<?> getColumnClass(int column) {
        return column == ID ? Long.class : Object.class;
    }

    @Override
    public Object getValueAt(int row, int column) {
        GoalInfo g = rows.get(row);
        switch (column) {
            case ID:
                return g.id();
            case GOAL:
                return g.goal();
            case ACTOR:
                return g.actor();
            case STATUS:
                return g.status();
            case ACTION_STATUS:
                return g.actionStatus();
            case FAIL_CONDITION:
                return g.failCondition() == null ? "" : g.failCondition();
            case TIME:
                return duration(g);
            default:
                throw new IndexOutOfBoundsException(column);
        }
    }

    /** {@code 0.25 s} from start to end (or now), empty while pending. */
    private String duration(GoalInfo g) {
        if (g.started() == 0) {
            return "";
        }
        long end = g.ended() != 0 ? g.ended() : clock.getAsLong();
        long ms = Math.max(0, end - g.started());
        return ms < 10_000 ? String.format(java.util.Locale.ROOT, "%.2f s", ms / 1000.0)
                : String.format(java.util.Locale.ROOT, "%.1f s", ms / 1000.0);
    }
}
