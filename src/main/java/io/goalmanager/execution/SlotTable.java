package io.goalmanager.execution;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * The variables of one action being compiled: each name gets a slot (an index into the running
 * action's {@code Object[]}) and a type, {@code Object} until a declaration or role says more.
 */
final class SlotTable {
    private final Map<String, Integer> index = new HashMap<>();
    private final List<Class<?>> types = new ArrayList<>();

    /** The slot of {@code name}, new when it has none; a typed use refines an {@code Object} slot. */
    int slot(String name, Class<?> type) {
        Integer s = index.get(name);
        if (s != null) {
            if (types.get(s) == Object.class && type != Object.class) {
                types.set(s, type);
            }
            return s;
        }
        index.put(name, types.size());
        types.add(type);
        return types.size() - 1;
    }

    /** The slot of {@code name}, a new untyped one when it has none. */
    int slot(String name) {
        Integer s = index.get(name);
        return s != null ? s : slot(name, Object.class);
    }

    /** The slot of a variable already collected. */
    int get(String name) {
        return index.get(name);
    }

    /** The slot of {@code name}, or null when the action has no such variable. */
    Integer find(String name) {
        return index.get(name);
    }

    /** The live name-to-slot map (templates resolve their variables through it). */
    Map<String, Integer> index() {
        return index;
    }

    /** The declared type of a slot ({@code Object} when undeclared); final once every variable is collected. */
    Class<?> type(int slot) {
        return types.get(slot);
    }

    Class<?>[] types() {
        return types.toArray(new Class<?>[0]);
    }

    /** {@code ?role} and {@code !local} names (others are predicate names or Prolog variables). */
    static boolean isVariableName(String name) {
        return name.startsWith("?") || name.startsWith("!");
    }
}
