package io.goalmanager.operators;

import io.goalmanager.action.Values;
import io.goalmanager.asl.TypeResolver;

import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;

/**
 * The classes scripts name by string ({@code op:newObject("java.util.ArrayList")},
 * {@code op:invokeStaticMethod("edu.tufts.hrilab.fol.Factory", ...)}): resolved as type names in
 * declarations are (java.lang and the project's types by simple name, DIARC's core names as their
 * counterparts here), and remembered, since a script calls them in loops and a failed class lookup
 * is slow. One per operator library.
 */
final class ClassLookup {
    private final Map<String, Class<?>> found = new ConcurrentHashMap<>();
    private volatile ClassLoader loader;

    /** The class {@code nameOrClass} names (a Class is itself). */
    Class<?> get(ClassLoader cl, Object nameOrClass) throws ClassNotFoundException {
        if (nameOrClass instanceof Class) {
            return (Class<?>) nameOrClass;
        }
        if (cl != loader) {
            found.clear(); // another class loader may see other classes
            loader = cl;
        }
        String name = Values.print(nameOrClass).trim();
        Class<?> c = found.get(name);
        if (c != null) {
            return c;
        }
        c = new TypeResolver(cl).resolve(name);
        if (c == null || c.isPrimitive()) {
            throw new ClassNotFoundException(name + ": " + TypeResolver.missingClassAdvice(name));
        }
        found.put(name, c);
        return c;
    }
}
