package io.goalmanager.execution.nodes.call;

import io.goalmanager.db.Operator;
import io.goalmanager.operators.BinaryFunction;

/**
 * The overload an {@code op:} call site chose for the argument classes it last saw, with what a
 * call needs of it read once: one object, so that async blocks running the same node never pair
 * one resolution's classes with another's operator.
 */
final class ResolvedOp {
    private final Class<?>[] classes;
    // the first two classes read without the array, for the two-argument check on every call
    private final Class<?> first;
    private final Class<?> second;
    final Operator.Function function;
    final Class<?>[] params;
    final boolean varargs;
    final boolean returnsValue;
    /** The function when the call may pass two arguments without an array, else null. */
    final BinaryFunction binary;

    ResolvedOp(Class<?>[] classes, Operator op) {
        this.classes = classes;
        this.first = classes.length == 2 ? classes[0] : null;
        this.second = classes.length == 2 ? classes[1] : null;
        this.function = op.getFunction();
        this.params = op.getParameterTypes(); // a copy, made once here instead of once per call
        this.varargs = op.isVarargs();
        this.returnsValue = op.returnsValue();
        this.binary = !varargs && params.length == 2 && function instanceof BinaryFunction
                ? (BinaryFunction) function : null;
    }

    /** True when the arguments have exactly the classes this resolution was made for (none null). */
    boolean holdsFor(Object[] a) {
        if (a.length != classes.length) {
            return false;
        }
        for (int i = 0; i < a.length; i++) {
            if (a[i] == null || a[i].getClass() != classes[i]) {
                return false;
            }
        }
        return true;
    }

    /** {@link #holdsFor(Object[])} for two arguments, without an array. */
    boolean holdsFor(Object a, Object b) {
        return first != null && a != null && b != null && a.getClass() == first && b.getClass() == second;
    }
}
