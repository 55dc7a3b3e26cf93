package io.goalmanager.execution;

/** Several return values of one call, copied to the variables on the left of {@code =}. */
final class MultiValue {
    final Object[] values;

    MultiValue(Object[] values) {
        this.values = values;
    }

    Object first() {
        return values.length == 0 ? null : values[0];
    }

    /** The first of several values, or {@code v} itself. */
    static Object single(Object v) {
        return v instanceof MultiValue ? ((MultiValue) v).first() : v;
    }
}
