package io.goalmanager.asl;

import io.goalmanager.asl.ast.TypeRef;

/**
 * Type names as the writer spells them: full class names ({@code java.lang.String}, {@code int},
 * {@code java.util.List[]}), except the project's own types that the loader finds without an
 * import ({@code Symbol}, {@code Predicate}, {@code ActionStatus}).
 */
final class TypeNames {
    // it tells whether a simple type name reads back as the same class
    private final TypeResolver types = new TypeResolver(defaultLoader());

    /** A type by its full name; one whose class was missing when loaded, by the name it had. */
    String of(TypeRef t) {
        if (t.isMissing()) {
            String dims = "";
            for (Class<?> c = t.type(); c.isArray(); c = c.getComponentType()) {
                dims += "[]";
            }
            return t.missing() + dims;
        }
        return of(t.type());
    }

    private String of(Class<?> c) {
        if (c.isArray()) {
            return of(c.getComponentType()) + "[]";
        }
        if (c.isPrimitive()) {
            return c.getName();
        }
        String simple = c.getSimpleName();
        if (c.getName().startsWith("io.goalmanager.") && !simple.isEmpty() && types.resolve(simple) == c) {
            return simple;
        }
        return c.getName();
    }

    private static ClassLoader defaultLoader() {
        ClassLoader cl = Thread.currentThread().getContextClassLoader();
        return cl != null ? cl : AslWriter.class.getClassLoader();
    }
}
