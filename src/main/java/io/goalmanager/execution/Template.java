package io.goalmanager.execution;

import io.goalmanager.action.Values;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Variable;

import java.util.AbstractMap;
import java.util.HashSet;
import java.util.List;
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
    /**
     * For a flat predicate (every argument a variable or ground, as {@code ticked(?n)}): per
     * argument the index in {@link #vars} its substitution looks up first and, for a typed
     * variable, second (its untyped form), or -1; null for other predicates. Binding one then
     * builds its arguments directly, without the bindings map and the substitution's walk.
     */
    private final int[] flatFirst;
    private final int[] flatSecond;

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
        boolean flat = vars.length > 0;
        for (Symbol a : predicate.getArgs()) {
            flat &= a.isVariable() || a.isGround();
        }
        if (flat) {
            int args = predicate.size();
            flatFirst = new int[args];
            flatSecond = new int[args];
            for (int a = 0; a < args; a++) {
                Symbol arg = predicate.get(a);
                // the keys Variable.substitute asks SlotBindings for, resolved once
                flatFirst[a] = arg.isVariable() ? keyIndex(arg) : -1;
                flatSecond[a] = arg.isVariable() && arg.hasType() ? keyIndex(new Variable(arg.getName())) : -1;
            }
        } else {
            flatFirst = null;
            flatSecond = null;
        }
    }

    /** The first of {@link #vars} equal to {@code key} (as {@link SlotBindings#get} finds it), or -1. */
    private int keyIndex(Symbol key) {
        for (int i = 0; i < vars.length; i++) {
            if (vars[i] == key || vars[i].equals(key)) {
                return i;
            }
        }
        return -1;
    }

    /** The predicate with the variables whose slots hold a value replaced by it. */
    Predicate bind(Object[] values) {
        if (vars.length == 0) {
            return predicate;
        }
        if (flatFirst != null) {
            return bindFlat(values);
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

    /**
     * What {@code predicate.substitute(new SlotBindings(vars, bound))} gives, for a flat predicate:
     * its arguments straight from the slots, up to two of them in one {@code List.of} (which the
     * predicate keeps), and the predicate itself when no slot holds a value.
     */
    private Predicate bindFlat(Object[] values) {
        int n = flatFirst.length;
        if (n == 1) {
            Symbol a = predicate.get(0);
            Symbol b = flatValue(0, values, a);
            return b == a ? predicate : new Predicate(predicate.getName(), List.of(b));
        }
        if (n == 2) {
            Symbol a0 = predicate.get(0);
            Symbol a1 = predicate.get(1);
            Symbol b0 = flatValue(0, values, a0);
            Symbol b1 = flatValue(1, values, a1);
            return b0 == a0 && b1 == a1 ? predicate : new Predicate(predicate.getName(), List.of(b0, b1));
        }
        Symbol[] out = null;
        for (int a = 0; a < n; a++) {
            Symbol arg = predicate.get(a);
            Symbol b = flatValue(a, values, arg);
            if (b != arg) {
                if (out == null) {
                    out = predicate.getArgs().toArray(new Symbol[n]);
                }
                out[a] = b;
            }
        }
        return out == null ? predicate : new Predicate(predicate.getName(), List.of(out));
    }

    /** Argument {@code a}'s value: its variable's slot's (or, typed, its untyped form's), else the argument. */
    private Symbol flatValue(int a, Object[] values, Symbol arg) {
        int k = flatFirst[a];
        Object v = k >= 0 ? values[slots[k]] : null;
        if (v == null && flatSecond[a] >= 0) {
            v = values[slots[flatSecond[a]]];
        }
        return v == null ? arg : Values.toSymbol(v);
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
