package io.goalmanager.db;

import java.util.Arrays;

/**
 * One overload of an {@code op:} operator: its name, parameter types (the last is an array when
 * {@code varargs}), whether it gives a value, and the function that computes it.
 */
public final class Operator {
    /** The computation of an operator. Arguments arrive already matched to the parameter types. */
    @FunctionalInterface
    public interface Function {
        Object apply(OperatorContext ctx, Object[] args) throws Exception;
    }

    private final String name;
    private final Class<?>[] parameterTypes;
    private final boolean varargs;
    private final boolean returnsValue;
    private final Function function;

    public Operator(String name, Class<?>[] parameterTypes, boolean varargs, boolean returnsValue, Function function) {
        this.name = name;
        this.parameterTypes = parameterTypes.clone();
        this.varargs = varargs;
        this.returnsValue = returnsValue;
        this.function = function;
        if (varargs && (parameterTypes.length == 0 || !parameterTypes[parameterTypes.length - 1].isArray())) {
            throw new IllegalArgumentException("a varargs operator ends with an array parameter: " + name);
        }
    }

    public String getName() {
        return name;
    }

    public Class<?>[] getParameterTypes() {
        return parameterTypes.clone();
    }

    Class<?>[] params() {
        return parameterTypes;
    }

    public boolean isVarargs() {
        return varargs;
    }

    public boolean returnsValue() {
        return returnsValue;
    }

    public Function getFunction() {
        return function;
    }

    @Override
    public String toString() {
        StringBuilder sb = new StringBuilder("op:").append(name).append('(');
        for (int i = 0; i < parameterTypes.length; i++) {
            if (i > 0) {
                sb.append(", ");
            }
            Class<?> p = parameterTypes[i];
            sb.append(varargs && i == parameterTypes.length - 1 ? p.getComponentType().getSimpleName() + "..." : p.getSimpleName());
        }
        return sb.append(')').toString();
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof Operator && ((Operator) o).name.equals(name)
                && Arrays.equals(((Operator) o).parameterTypes, parameterTypes);
    }

    @Override
    public int hashCode() {
        return name.hashCode() * 31 + Arrays.hashCode(parameterTypes);
    }
}
