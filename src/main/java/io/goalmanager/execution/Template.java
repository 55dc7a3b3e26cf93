package io.goalmanager.execution;

import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Variable;

import java.util.AbstractMap;
import java.util.HashSet;
import java.util.Map;
import java.util.Set;

/**
 * A predicate of a script (condition, effect, predicate value) with its variables resolved to
 * slots once, at compile time: binding it substitutes the values of the bound slots and leaves
 * the others free.
 */
public final class Template {
    final Predicate predicate;
    private final Variable[] vars;
    private final int[] slots;

    Template(Predicate predicate, Map<String, Integer> slotIndex) {
        this.predicate = predicate;
        Variable[] all = predicate.getVariables().toArray(new Variable[0]);
        int n = 0;
        for (Variable v : all) {
            if (slotIndex.containsKey(v.getName())) {
                n++;
            }
        }
        this.vars = new Variable[n];
        this.slots = new int[n];
        int i = 0;
        for (Variable v : all) {
            Integer s = slotIndex.get(v.getName());
            if (s != null) {
                vars[i] = v;
                slots[i++] = s;
            }
        }
    }

    /** The predicate with the variables whose slots hold a value replaced by it. */
    Predicate bind(Object[] values) {
        if (vars.length == 0) {
            return predicate;
        }
        Symbol[] bound = null;
        for (int i = 0; i < vars.length; i++) {
            Object v = values[slots[i]];
            if (v != null) {
                if (bound == null) {
                    bound = new Symbol[vars.length];
                }
                bound[i] = Values.toSymbol(v);
            }
        }
        return bound == null ? predicate : predicate.substitute(new SlotBindings(vars, bound));
    }

    /** A tiny read-only map over the template's variables (a linear scan beats hashing for a few). */
    private static final class SlotBindings extends AbstractMap<Variable, Symbol> {
        private final Variable[] keys;
        private final Symbol[] values;

        SlotBindings(Variable[] keys, Symbol[] values) {
            this.keys = keys;
            this.values = values;
        }

        @Override
        public Symbol get(Object key) {
            for (int i = 0; i < keys.length; i++) {
                if (keys[i] == key || keys[i].equals(key)) {
                    return values[i];
                }
            }
            return null;
        }

        @Override
        public boolean isEmpty() {
            return false;
        }

        @Override
        public Set<Map.Entry<Variable, Symbol>> entrySet() {
            Set<Map.Entry<Variable, Symbol>> out = new HashSet<>();
            for (int i = 0; i < keys.length; i++) {
                if (values[i] != null) {
                    out.add(new SimpleImmutableEntry<>(keys[i], values[i]));
                }
            }
            return out;
        }
    }

    /** Stores the values a solution gives to variables whose slots are still empty. */
    void bindBack(Object[] values, Class<?>[] types, Map<Variable, Symbol> solution) {
        if (solution == null || solution.isEmpty()) {
            return;
        }
        for (int i = 0; i < vars.length; i++) {
            int s = slots[i];
            if (values[s] == null) {
                Symbol v = solution.get(vars[i]);
                if (v != null && !v.isVariable()) {
                    try {
                        values[s] = Values.convert(v, types[s]);
                    } catch (ClassCastException e) {
                        values[s] = v;
                    }
                }
            }
        }
    }

    @Override
    public String toString() {
        return predicate.toString();
    }
}
