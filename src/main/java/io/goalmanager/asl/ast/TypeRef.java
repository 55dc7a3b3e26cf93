package io.goalmanager.asl.ast;

import java.util.Objects;

/**
 * A resolved Java type as written in a script ({@code MyStr}, {@code java.lang.String}, {@code int}).
 * Equal when the resolved classes are equal, whatever spelling was used.
 *
 * <p>A type whose class is not on the class path ({@code javax.vecmath.Point3d} without its jar)
 * is {@code java.lang.Object} with {@link #missing()} naming the class: the variable holds any
 * value, and the script can be written back with the name it had.
 *
 * @param missing the full name of the class that could not be found, or null when it resolved
 */
public record TypeRef(Class<?> type, String written, String missing) {
    /** The type of variables declared by use ({@code java.lang.Object}). */
    public static final TypeRef OBJECT = new TypeRef(Object.class, "java.lang.Object");

    public TypeRef {
        if (type == null) {
            throw new IllegalArgumentException("type");
        }
    }

    /** A type that resolved to {@code type}. */
    public TypeRef(Class<?> type, String written) {
        this(type, written, null);
    }

    /** A type whose class {@code className} is not on the class path: it holds any value. */
    public static TypeRef missing(String written, String className) {
        return new TypeRef(Object.class, written, className);
    }

    /** True when the class of this type was not found (the type is then {@code Object}). */
    public boolean isMissing() {
        return missing != null;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof TypeRef && ((TypeRef) o).type == type && Objects.equals(((TypeRef) o).missing, missing);
    }

    @Override
    public int hashCode() {
        return type.hashCode() * 31 + Objects.hashCode(missing);
    }

    @Override
    public String toString() {
        return written;
    }
}
