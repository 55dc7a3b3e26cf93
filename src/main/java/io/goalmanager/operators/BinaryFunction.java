package io.goalmanager.operators;

import io.goalmanager.db.Operator;
import io.goalmanager.db.OperatorContext;

/**
 * The computation of an operator with exactly two fixed parameters that takes its arguments one by
 * one, so it cannot keep an argument array: the interpreter calls it without building one (an
 * {@code op:+} in a loop allocates only its result). Called through {@link Operator.Function} it
 * behaves the same.
 */
@FunctionalInterface
public interface BinaryFunction extends Operator.Function {
    /** The value for the arguments {@code a} and {@code b}, already matched to the parameter types. */
    Object apply(OperatorContext ctx, Object a, Object b) throws Exception;

    @Override
    default Object apply(OperatorContext ctx, Object[] args) throws Exception {
        return apply(ctx, args[0], args[1]);
    }
}
