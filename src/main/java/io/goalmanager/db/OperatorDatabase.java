package io.goalmanager.db;

import io.goalmanager.operators.StandardOperators;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import java.util.concurrent.ConcurrentHashMap;

/** The operators scripts call with {@code op:}, by name, with their overloads. Thread-safe. */
public final class OperatorDatabase {
    private final Map<String, List<Operator>> byName = new ConcurrentHashMap<>();

    /** A database with the standard operator library ({@code docs/semantics.md#operators}). */
    public static OperatorDatabase standard() {
        OperatorDatabase db = new OperatorDatabase();
        StandardOperators.registerAll(db);
        return db;
    }

    /** Adds an overload; one with the same name and parameter types replaces the old one. */
    public void register(Operator op) {
        byName.compute(op.getName(), (k, old) -> {
            List<Operator> list = old == null ? new ArrayList<>() : new ArrayList<>(old);
            list.remove(op);
            list.add(op);
            return Collections.unmodifiableList(list);
        });
    }

    /** True when an operator of that name exists. */
    public boolean has(String name) {
        return byName.containsKey(name);
    }

    /** The overloads of {@code name}, empty when there are none. */
    public List<Operator> get(String name) {
        return byName.getOrDefault(name, List.of());
    }

    /** Every operator name, sorted. */
    public Set<String> names() {
        return new TreeSet<>(byName.keySet());
    }
}
