package io.goalmanager.operators;

import io.goalmanager.action.Values;
import io.goalmanager.fol.Symbol;

import java.util.Objects;

/** How scripts compare values: numbers by value (2 == 2.0), symbols with numeric names as numbers. */
public final class Comparisons {
    private Comparisons() {
    }

    /** Numbers compare by value (2 == 2.0); other Comparables by compareTo; symbols with numeric names as numbers. */
    public static int compare(Object x, Object y) {
        Object a = numeric(x);
        Object b = numeric(y);
        if (a instanceof Number && b instanceof Number) {
            return Double.compare(((Number) a).doubleValue(), ((Number) b).doubleValue());
        }
        if (a instanceof Comparable && a.getClass().isInstance(b)) {
            @SuppressWarnings("unchecked")
            Comparable<Object> ca = (Comparable<Object>) a;
            return ca.compareTo(b);
        }
        if (a == null || b == null) {
            throw new IllegalArgumentException("cannot compare " + Values.print(x) + " with " + Values.print(y));
        }
        return Values.print(a).compareTo(Values.print(b));
    }

    private static Object numeric(Object o) {
        if (o instanceof Symbol && ((Symbol) o).isNumber()) {
            return Double.parseDouble(((Symbol) o).getName());
        }
        return o;
    }

    public static boolean same(Object x, Object y) {
        Object a = numeric(x);
        Object b = numeric(y);
        if (a instanceof Number && b instanceof Number) {
            return ((Number) a).doubleValue() == ((Number) b).doubleValue();
        }
        if (Objects.equals(a, b)) {
            return true;
        }
        // a Symbol and a String with the same text are the same value to a script
        if ((a instanceof Symbol && b instanceof String) || (a instanceof String && b instanceof Symbol)) {
            return Values.print(a).equals(Values.print(b));
        }
        return false;
    }
}
