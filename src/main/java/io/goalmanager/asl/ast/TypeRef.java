package io.goalmanager.asl.ast;

/**
 * A resolved Java type as written in a script ({@code MyStr}, {@code java.lang.String}, {@code int}).
 * Equal when the resolved classes are equal, whatever spelling was used.
 */
public record TypeRef(Class<?> type, String written) {
    /** The type of variables declared by use ({@code java.lang.Object}). */
    public static final TypeRef OBJECT = new TypeRef(Object.class, "java.lang.Object");

    public TypeRef {
        if (type == null) {
            throw new IllegalArgumentException("type");
        }
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof TypeRef && ((TypeRef) o).type == type;
    }

    @Override
    public int hashCode() {
        return type.hashCode();
    }

    @Override
    public String toString() {
        return written;
    }
}
