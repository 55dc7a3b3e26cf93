package io.goalmanager.editor;

import io.goalmanager.state.StateChange;

import javax.swing.table.AbstractTableModel;
import java.time.Instant;
import java.time.ZoneId;
import java.time.format.DateTimeFormatter;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;

/**
 * The state history as table rows: sequence number, time, what changed (+ asserted, - retracted),
 * the fact, the goal and the action (or other source) that caused it. Rows stay in sequence
 * order however changes arrive (listeners on several threads may deliver them out of order);
 * a change seen twice (the snapshot at start and a listener event) is shown once. At most
 * {@code limit} rows are kept, the oldest dropped first. Belongs to the event dispatch thread.
 */
final class HistoryTableModel extends AbstractTableModel {
    static final int SEQUENCE = 0;
    static final int TIME = 1;
    static final int CHANGE = 2;
    static final int FACT = 3;
    static final int GOAL = 4;
    static final int CAUSE = 5;
    private static final String[] COLUMNS = {"#", "Time", "Change", "Fact", "Goal", "Caused by"};
    private static final DateTimeFormatter TIME_FORMAT =
            DateTimeFormatter.ofPattern("HH:mm:ss.SSS").withZone(ZoneId.systemDefault());

    private final List<StateChange> rows = new ArrayList<>();
    private final Set<Long> seen = new HashSet<>();
    private final int limit;

    HistoryTableModel(int limit) {
        this.limit = limit;
    }

    /** Adds changes (any order, duplicates ignored). */
    void addAll(List<StateChange> changes) {
        for (StateChange c : changes) {
            if (!seen.add(c.getSequence())) {
                continue;
            }
            int at = rows.size();
            while (at > 0 && rows.get(at - 1).getSequence() > c.getSequence()) {
                at--;
            }
            rows.add(at, c);
            fireTableRowsInserted(at, at);
        }
        if (rows.size() > limit) {
            int drop = rows.size() - limit;
            for (int i = 0; i < drop; i++) {
                seen.remove(rows.get(i).getSequence());
            }
            rows.subList(0, drop).clear();
            fireTableRowsDeleted(0, drop - 1);
        }
    }

    StateChange changeAt(int row) {
        return rows.get(row);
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
        return column == SEQUENCE || column == GOAL ? Long.class : String.class;
    }

    @Override
    public Object getValueAt(int row, int column) {
        StateChange c = rows.get(row);
        switch (column) {
            case SEQUENCE:
                return c.getSequence();
            case TIME:
                return TIME_FORMAT.format(Instant.ofEpochMilli(c.getTimeMillis()));
            case CHANGE:
                return c.getKind() == StateChange.Kind.ASSERT ? "+ assert" : "\u2212 retract";
            case FACT:
                return c.getFact().toString();
            case GOAL:
                return c.getCause().getGoalId() == 0 ? null : c.getCause().getGoalId();
            case CAUSE:
                return c.getCause().getSource();
            default:
                throw new IndexOutOfBoundsException(column);
        }
    }
}
