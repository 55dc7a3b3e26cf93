package io.goalmanager.editor;

import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Variable;

import javax.swing.table.AbstractTableModel;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * The answer to a belief query as a table: one column per variable (in the order the query
 * writes them), one row per solution. A query without variables has one column, {@code holds},
 * with one row: yes or no. Belongs to the event dispatch thread.
 */
final class BindingsTableModel extends AbstractTableModel {
    private final List<String> columns = new ArrayList<>();
    private final List<List<String>> rows = new ArrayList<>();

    /** Shows the solutions of {@code query}. */
    void setResult(String query, List<Map<Variable, Symbol>> solutions) {
        columns.clear();
        rows.clear();
        Set<String> names = new LinkedHashSet<>();
        for (Map<Variable, Symbol> s : solutions) {
            for (Variable v : s.keySet()) {
                names.add(v.getName());
            }
        }
        List<String> ordered = new ArrayList<>(names);
        ordered.sort(Comparator.comparingInt((String n) -> position(query, n)).thenComparing(n -> n));
        columns.addAll(ordered);
        if (columns.isEmpty()) {
            columns.add("holds");
            rows.add(List.of(solutions.isEmpty() ? "no" : "yes"));
        } else {
            for (Map<Variable, Symbol> s : solutions) {
                List<String> row = new ArrayList<>();
                for (String c : columns) {
                    Symbol value = null;
                    for (Map.Entry<Variable, Symbol> e : s.entrySet()) {
                        if (e.getKey().getName().equals(c)) {
                            value = e.getValue();
                        }
                    }
                    row.add(value == null ? "" : value.toString());
                }
                rows.add(row);
            }
        }
        fireTableStructureChanged();
    }

    /** Shows nothing. */
    void clear() {
        columns.clear();
        rows.clear();
        fireTableStructureChanged();
    }

    private static int position(String query, String name) {
        int i = query.indexOf(name);
        return i < 0 ? Integer.MAX_VALUE : i;
    }

    @Override
    public int getRowCount() {
        return rows.size();
    }

    @Override
    public int getColumnCount() {
        return columns.size();
    }

    @Override
    public String getColumnName(int column) {
        return columns.get(column);
    }

    @Override
    public Object getValueAt(int row, int column) {
        return rows.get(row).get(column);
    }
}
