package io.goalmanager.operators;

import java.lang.reflect.Array;
import java.lang.reflect.Constructor;
import java.lang.reflect.Executable;
import java.lang.reflect.Method;
import java.lang.reflect.Modifier;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.function.Function;
import java.util.function.Predicate;

/**
 * Overload resolution the way Java does it, by the runtime classes of the arguments: first
 * candidates applicable by subtyping and primitive widening alone, then with boxing, then by
 * variable arity; among the applicable ones the most specific wins (the first on a tie). Numbers,
 * booleans and characters count as primitives, like literals in Java source.
 */
public final class Overloads {
    private static final Map<Class<?>, Class<?>> UNBOX = Map.of(
            Integer.class, int.class, Long.class, long.class, Double.class, double.class,
            Float.class, float.class, Boolean.class, boolean.class, Short.class, short.class,
            Byte.class, byte.class, Character.class, char.class);

    private Overloads() {
    }

    /** The chosen candidate for {@code args}, or null when none is applicable. */
    public static <T> T select(List<T> candidates, Function<T, Class<?>[]> params, Predicate<T> varargs, Object[] args) {
        for (int phase = 1; phase <= 3; phase++) {
            List<T> applicable = new ArrayList<>(2);
            for (T c : candidates) {
                if (applicable(params.apply(c), varargs.test(c), args, phase)) {
                    applicable.add(c);
                }
            }
            if (!applicable.isEmpty()) {
                T best = applicable.get(0);
                for (int i = 1; i < applicable.size(); i++) {
                    T c = applicable.get(i);
                    if (moreSpecific(params.apply(c), params.apply(best)) && !moreSpecific(params.apply(best), params.apply(c))) {
                        best = c;
                    }
                }
                return best;
            }
        }
        return null;
    }

    /** The arguments arranged for a call: the variable-arity tail packed into its array. */
    public static Object[] arrange(Class<?>[] params, boolean varargs, Object[] args) {
        if (!varargs) {
            return args;
        }
        int fixed = params.length - 1;
        if (args.length == params.length) {
            Object last = args[fixed];
            if (last == null || params[fixed].isInstance(last)) {
                return args; // the array passed as is
            }
        }
        Object[] out = new Object[params.length];
        System.arraycopy(args, 0, out, 0, fixed);
        Class<?> component = params[fixed].getComponentType();
        Object tail = Array.newInstance(component, args.length - fixed);
        for (int i = fixed; i < args.length; i++) {
            Array.set(tail, i - fixed, args[i]);
        }
        out[fixed] = tail;
        return out;
    }

    private static boolean applicable(Class<?>[] params, boolean varargs, Object[] args, int phase) {
        if (phase < 3) {
            if (params.length != args.length) {
                return false;
            }
            for (int i = 0; i < args.length; i++) {
                if (!fits(params[i], args[i], phase == 2)) {
                    return false;
                }
            }
            return true;
        }
        if (!varargs || args.length < params.length - 1) {
            return false;
        }
        int fixed = params.length - 1;
        for (int i = 0; i < fixed; i++) {
            if (!fits(params[i], args[i], true)) {
                return false;
            }
        }
        Class<?> component = params[fixed].getComponentType();
        for (int i = fixed; i < args.length; i++) {
            if (!fits(component, args[i], true)) {
                return false;
            }
        }
        return true;
    }

    /**
     * Whether {@code arg} fits {@code param}. A number, boolean or character of a script is taken
     * as a Java primitive, as a literal is in Java source: {@code op:remove(list, 0)} removes by
     * index, like {@code list.remove(0)}; it fits a reference parameter only with boxing (loose).
     */
    private static boolean fits(Class<?> param, Object arg, boolean loose) {
        if (arg == null) {
            return !param.isPrimitive();
        }
        Class<?> c = arg.getClass();
        Class<?> prim = UNBOX.get(c);
        if (prim != null) {
            if (param.isPrimitive()) {
                return widens(prim, param);
            }
            return loose && param.isAssignableFrom(c);
        }
        return !param.isPrimitive() && param.isAssignableFrom(c);
    }

    /** Primitive identity or widening conversion from {@code from} to {@code to}. */
    static boolean widens(Class<?> from, Class<?> to) {
        if (from == to) {
            return true;
        }
        if (from == boolean.class || to == boolean.class || to == char.class) {
            return false;
        }
        int f = rank(from);
        int t = rank(to);
        if (from == char.class) {
            return t >= rank(int.class);
        }
        return f < t && to != short.class || (from == byte.class && to == short.class);
    }

    private static int rank(Class<?> p) {
        if (p == byte.class) {
            return 1;
        }
        if (p == short.class || p == char.class) {
            return 2;
        }
        if (p == int.class) {
            return 3;
        }
        if (p == long.class) {
            return 4;
        }
        if (p == float.class) {
            return 5;
        }
        return 6;
    }

    private static boolean moreSpecific(Class<?>[] a, Class<?>[] b) {
        int n = Math.min(a.length, b.length);
        for (int i = 0; i < n; i++) {
            if (!subtype(a[i], b[i])) {
                return false;
            }
        }
        return true;
    }

    private static boolean subtype(Class<?> a, Class<?> b) {
        if (a.isPrimitive() && b.isPrimitive()) {
            return widens(a, b);
        }
        if (a.isPrimitive() != b.isPrimitive()) {
            return a.isPrimitive(); // after unboxing, the primitive is the closer match
        }
        return b.isAssignableFrom(a);
    }

    // ------------------------------------------------------------------ reflection

    /** The public methods named {@code name} of {@code type}, made callable through a public declaring type. */
    public static List<Method> methods(Class<?> type, String name, boolean statics) {
        List<Method> out = new ArrayList<>();
        for (Method m : type.getMethods()) {
            if (m.getName().equals(name) && Modifier.isStatic(m.getModifiers()) == statics && !m.isBridge()) {
                Method acc = accessible(m);
                if (acc != null) {
                    out.add(acc);
                }
            }
        }
        return out;
    }

    /** The public constructors of {@code type}. */
    public static List<Constructor<?>> constructors(Class<?> type) {
        return List.of(type.getConstructors());
    }

    /** Chooses among methods or constructors for {@code args}. */
    public static <E extends Executable> E choose(List<E> candidates, Object[] args) {
        return select(candidates, Executable::getParameterTypes, Executable::isVarArgs, args);
    }

    /**
     * A version of {@code m} that reflection may call: methods of non-public classes (say a
     * private List implementation) are looked up in their public supertypes.
     */
    static Method accessible(Method m) {
        if (Modifier.isPublic(m.getDeclaringClass().getModifiers()) && isExported(m.getDeclaringClass())) {
            return m;
        }
        for (Class<?> c = m.getDeclaringClass(); c != null; c = c.getSuperclass()) {
            Method found = inPublic(c, m);
            if (found != null) {
                return found;
            }
        }
        return null;
    }

    private static Method inPublic(Class<?> c, Method m) {
        if (Modifier.isPublic(c.getModifiers()) && isExported(c)) {
            try {
                return c.getMethod(m.getName(), m.getParameterTypes());
            } catch (NoSuchMethodException e) {
                // not declared here
            }
        }
        for (Class<?> i : c.getInterfaces()) {
            Method found = inPublic(i, m);
            if (found != null) {
                return found;
            }
        }
        return null;
    }

    private static boolean isExported(Class<?> c) {
        Module mod = c.getModule();
        return !mod.isNamed() || mod.isExported(c.getPackageName());
    }
}
