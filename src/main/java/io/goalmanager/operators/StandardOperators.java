package io.goalmanager.operators;

import io.goalmanager.action.Values;
import io.goalmanager.db.Operator;
import io.goalmanager.db.OperatorContext;
import io.goalmanager.db.OperatorDatabase;
import io.goalmanager.fol.Factory;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;

import java.lang.reflect.Constructor;
import java.lang.reflect.InvocationTargetException;
import java.lang.reflect.Method;
import java.lang.reflect.Modifier;
import java.util.ArrayList;
import java.util.Collection;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Set;

/**
 * The standard {@code op:} library: arithmetic, comparison, logic, sleep/random/log, Java object
 * creation and reflective calls, and collections ({@code docs/semantics.md#operators}, {@code docs/language.md#operators}).
 */
public final class StandardOperators {
    private StandardOperators() {
    }

    /** A database with the standard operator library ({@code docs/semantics.md#operators}). */
    public static OperatorDatabase database() {
        OperatorDatabase db = new OperatorDatabase();
        registerAll(db);
        return db;
    }

    /** Registers every standard operator into {@code db}. */
    public static void registerAll(OperatorDatabase db) {
        arithmetic(db);
        comparison(db);
        logic(db);
        misc(db);
        ClassLookup classes = new ClassLookup();
        java(db, classes);
        collections(db, classes);
        strings(db);
        fol(db);
        factory(db);
    }

    // ------------------------------------------------------------------ helpers

    private static void fn(OperatorDatabase db, String name, Operator.Function f, Class<?>... params) {
        db.register(new Operator(name, params, false, true, f));
    }

    /** A two-argument operator the interpreter calls without an argument array. */
    private static void fn2(OperatorDatabase db, String name, BinaryFunction f, Class<?> first, Class<?> second) {
        db.register(new Operator(name, new Class<?>[] {first, second}, false, true, f));
    }

    private static void proc(OperatorDatabase db, String name, Operator.Function f, Class<?>... params) {
        db.register(new Operator(name, params, false, false, f));
    }

    private static void varargs(OperatorDatabase db, String name, boolean returnsValue, Operator.Function f, Class<?>... params) {
        db.register(new Operator(name, params, true, returnsValue, f));
    }

    private static double d(Object o) {
        return ((Number) o).doubleValue();
    }

    // ------------------------------------------------------------------ arithmetic

    private static void arithmetic(OperatorDatabase db) {
        Class<?> n = Number.class;
        fn2(db, "+", (c, a, b) -> d(a) + d(b), n, n);
        fn2(db, "-", (c, a, b) -> d(a) - d(b), n, n);
        fn2(db, "*", (c, a, b) -> d(a) * d(b), n, n);
        fn2(db, "/", (c, a, b) -> d(a) / d(b), n, n);
        fn2(db, "%", (c, a, b) -> d(a) % d(b), n, n);
        fn(db, "++", (c, a) -> ((Number) a[0]).intValue() + 1, n);
        fn(db, "--", (c, a) -> ((Number) a[0]).intValue() - 1, n);
        fn(db, "round", (c, a) -> (int) Math.round(d(a[0])), n);
    }

    // ------------------------------------------------------------------ comparison

    private static void comparison(OperatorDatabase db) {
        Class<?> o = Object.class;
        fn2(db, "==", (c, a, b) -> Comparisons.same(a, b), o, o);
        fn2(db, "!=", (c, a, b) -> !Comparisons.same(a, b), o, o);
        for (String name : List.of("gt", ">")) {
            fn2(db, name, (c, a, b) -> Comparisons.compare(a, b) > 0, o, o);
        }
        for (String name : List.of("ge", "geq", ">=")) {
            fn2(db, name, (c, a, b) -> Comparisons.compare(a, b) >= 0, o, o);
        }
        for (String name : List.of("lt", "<")) {
            fn2(db, name, (c, a, b) -> Comparisons.compare(a, b) < 0, o, o);
        }
        for (String name : List.of("le", "leq", "<=")) {
            fn2(db, name, (c, a, b) -> Comparisons.compare(a, b) <= 0, o, o);
        }
        fn2(db, "equals", (c, a, b) -> Objects.equals(a, b), o, o);
        fn2(db, "notEquals", (c, a, b) -> !Objects.equals(a, b), o, o);
        // DIARC's equalsValue(Symbol, Symbol): the same name and arguments, whatever the semantic
        // types; other values are read as symbols, as DIARC converts any value to a Symbol parameter
        fn(db, "equalsValue", (c, a) -> a[0] != null && a[1] != null
                && Values.toSymbol(a[0]).untyped().equals(Values.toSymbol(a[1]).untyped()), o, o);
    }

    // ------------------------------------------------------------------ logic

    private static void logic(OperatorDatabase db) {
        Class<?> b = Boolean.class;
        fn(db, "!", (c, a) -> !(Boolean) a[0], b);
        fn(db, "not", (c, a) -> !(Boolean) a[0], b);
        Operator.Function and = (c, a) -> {
            for (Object x : (Object[]) a[0]) {
                if (!Boolean.TRUE.equals(x)) {
                    return false;
                }
            }
            return true;
        };
        varargs(db, "and", true, and, Boolean[].class);
        varargs(db, "&&", true, and, Boolean[].class);
        Operator.Function or = (c, a) -> {
            for (Object x : (Object[]) a[0]) {
                if (Boolean.TRUE.equals(x)) {
                    return true;
                }
            }
            return false;
        };
        varargs(db, "||", true, or, Boolean[].class);
        varargs(db, "or", true, or, Boolean[].class);
    }

    // ------------------------------------------------------------------ misc

    private static void misc(OperatorDatabase db) {
        proc(db, "sleep", (c, a) -> {
            c.sleep(((Number) a[0]).longValue());
            return null;
        }, Number.class);
        fn(db, "randomInt", (c, a) -> {
            int lo = ((Number) a[0]).intValue();
            int hi = ((Number) a[1]).intValue();
            if (hi <= lo) {
                throw new IllegalArgumentException("randomInt needs lower < upper, got " + lo + " and " + hi);
            }
            return lo + c.random().nextInt(hi - lo);
        }, Number.class, Number.class);
        fn(db, "randomDouble", (c, a) -> {
            double lo = d(a[0]);
            double hi = d(a[1]);
            if (hi <= lo) {
                throw new IllegalArgumentException("randomDouble needs lower < upper, got " + lo + " and " + hi);
            }
            return lo + c.random().nextDouble() * (hi - lo);
        }, Number.class, Number.class);
        proc(db, "log", (c, a) -> {
            c.log(Values.print(a[0]), Values.print(a[1]));
            return null;
        }, Object.class, Object.class);
        fn(db, "isNull", (c, a) -> a[0] == null, Object.class);
        fn(db, "isVariable", (c, a) -> ((Symbol) a[0]).isVariable(), Symbol.class);
        fn(db, "setNull", (c, a) -> null);
    }

    // ------------------------------------------------------------------ java

    private static Object unwrap(InvocationTargetException e) throws Exception {
        Throwable t = e.getCause();
        if (t instanceof Exception) {
            throw (Exception) t;
        }
        if (t instanceof Error) {
            throw (Error) t;
        }
        throw e;
    }

    private static void java(OperatorDatabase db, ClassLookup classes) {
        varargs(db, "newObject", true, (c, a) -> {
            Class<?> type = classes.get(c.classLoader(), a[0]);
            Object[] args = (Object[]) a[1];
            Constructor<?> k = Overloads.choose(Overloads.constructors(type), args);
            if (k == null) {
                throw new NoSuchMethodException("no constructor of " + type.getName() + " takes " + describe(args));
            }
            try {
                return k.newInstance(Overloads.arrange(k.getParameterTypes(), k.isVarArgs(), args));
            } catch (InvocationTargetException e) {
                return unwrap(e);
            }
        }, Object.class, Object[].class);
        varargs(db, "invokeMethod", true, (c, a) -> {
            Object target = a[0];
            if (target == null) {
                throw new NullPointerException("invokeMethod on null");
            }
            String name = Values.print(a[1]);
            Object[] args = (Object[]) a[2];
            Method m = Overloads.choose(Overloads.methods(target.getClass(), name, false), args);
            if (m == null) {
                throw new NoSuchMethodException("no method " + name + " of " + target.getClass().getName()
                        + " takes " + describe(args));
            }
            try {
                return m.invoke(target, Overloads.arrange(m.getParameterTypes(), m.isVarArgs(), args));
            } catch (InvocationTargetException e) {
                return unwrap(e);
            }
        }, Object.class, Object.class, Object[].class);
        varargs(db, "invokeStaticMethod", true, (c, a) -> {
            Class<?> type = classes.get(c.classLoader(), a[0]);
            String name = Values.print(a[1]);
            Object[] args = (Object[]) a[2];
            Method m = Overloads.choose(Overloads.methods(type, name, true), args);
            if (m == null) {
                throw new NoSuchMethodException("no static method " + name + " of " + type.getName()
                        + " takes " + describe(args));
            }
            try {
                return m.invoke(null, Overloads.arrange(m.getParameterTypes(), m.isVarArgs(), args));
            } catch (InvocationTargetException e) {
                return unwrap(e);
            }
        }, Object.class, Object.class, Object[].class);
    }

    private static String describe(Object[] args) {
        if (args.length == 0) {
            return "no arguments";
        }
        StringBuilder sb = new StringBuilder("(");
        for (int i = 0; i < args.length; i++) {
            if (i > 0) {
                sb.append(", ");
            }
            sb.append(args[i] == null ? "null" : args[i].getClass().getSimpleName());
        }
        return sb.append(')').toString();
    }

    // ------------------------------------------------------------------ collections

    @SuppressWarnings({"unchecked", "rawtypes"})
    private static void collections(OperatorDatabase db, ClassLookup classes) {
        Class<?> col = Collection.class;
        Class<?> list = List.class;
        Class<?> set = Set.class;
        Class<?> map = Map.class;
        Class<?> o = Object.class;
        fn(db, "newArrayList", (c, a) -> {
            classes.get(c.classLoader(), a[0]);
            return new ArrayList<>();
        }, o);
        fn(db, "newArrayList", (c, a) -> new ArrayList<>());
        fn(db, "newHashSet", (c, a) -> {
            classes.get(c.classLoader(), a[0]);
            return new HashSet<>();
        }, o);
        fn(db, "newHashSet", (c, a) -> new HashSet<>());
        fn(db, "newHashMap", (c, a) -> {
            classes.get(c.classLoader(), a[0]);
            classes.get(c.classLoader(), a[1]);
            return new HashMap<>();
        }, o, o);
        fn(db, "newHashMap", (c, a) -> new HashMap<>());

        proc(db, "clear", (c, a) -> {
            ((Collection) a[0]).clear();
            return null;
        }, col);
        proc(db, "clear", (c, a) -> {
            ((Map) a[0]).clear();
            return null;
        }, map);
        fn(db, "isEmpty", (c, a) -> ((Collection) a[0]).isEmpty(), col);
        fn(db, "isEmpty", (c, a) -> ((Map) a[0]).isEmpty(), map);
        fn(db, "size", (c, a) -> ((Collection) a[0]).size(), col);
        fn(db, "size", (c, a) -> ((Map) a[0]).size(), map);

        fn(db, "add", (c, a) -> ((Collection) a[0]).add(a[1]), col, o);
        proc(db, "add", (c, a) -> {
            ((List) a[0]).add((Integer) a[1], a[2]);
            return null;
        }, list, int.class, o);
        fn(db, "addAll", (c, a) -> ((Collection) a[0]).addAll((Collection) a[1]), col, col);
        fn(db, "contains", (c, a) -> ((Collection) a[0]).contains(a[1]), col, o);
        fn(db, "get", (c, a) -> ((List) a[0]).get((Integer) a[1]), list, int.class);
        fn(db, "get", (c, a) -> ((Map) a[0]).get(a[1]), map, o);
        fn(db, "remove", (c, a) -> ((List) a[0]).remove((int) (Integer) a[1]), list, int.class);
        fn(db, "remove", (c, a) -> ((Collection) a[0]).remove(a[1]), col, o);
        fn(db, "remove", (c, a) -> ((Map) a[0]).remove(a[1]), map, o);
        fn(db, "set", (c, a) -> ((List) a[0]).set((Integer) a[1], a[2]), list, int.class, o);
        fn(db, "subList", (c, a) -> new ArrayList<>(((List) a[0]).subList((Integer) a[1], (Integer) a[2])),
                list, int.class, int.class);

        fn(db, "containsKey", (c, a) -> ((Map) a[0]).containsKey(a[1]), map, o);
        fn(db, "containsValue", (c, a) -> ((Map) a[0]).containsValue(a[1]), map, o);
        fn(db, "entrySet", (c, a) -> ((Map) a[0]).entrySet(), map);
        fn(db, "keySet", (c, a) -> ((Map) a[0]).keySet(), map);
        fn(db, "values", (c, a) -> ((Map) a[0]).values(), map);
        fn(db, "put", (c, a) -> ((Map) a[0]).put(a[1], a[2]), map, o, o);
    }

    // ------------------------------------------------------------------ FOL terms

    private static void fol(OperatorDatabase db) {
        fn(db, "getName", (c, a) -> ((Symbol) a[0]).getName(), Symbol.class);
        fn(db, "size", (c, a) -> ((Term) a[0]).size(), Term.class);
        fn(db, "getArg", (c, a) -> ((Term) a[0]).get((Integer) a[1]), Term.class, int.class);
        fn(db, "getArgs", (c, a) -> ((Term) a[0]).getArgs(), Term.class);
        fn(db, "getVars", (c, a) -> ((Term) a[0]).getVariables(), Term.class);
    }

    /** The public static methods of {@link Factory}, by their names: createPredicate, createSymbol, ... */
    private static void factory(OperatorDatabase db) {
        for (Method m : Factory.class.getMethods()) {
            if (Modifier.isStatic(m.getModifiers()) && m.getDeclaringClass() == Factory.class) {
                db.register(new Operator(m.getName(), m.getParameterTypes(), m.isVarArgs(), true, (c, a) -> {
                    try {
                        return m.invoke(null, a);
                    } catch (InvocationTargetException e) {
                        return unwrap(e);
                    }
                }));
            }
        }
    }

    // ------------------------------------------------------------------ strings

    private static void strings(OperatorDatabase db) {
        Class<?> o = Object.class;
        fn(db, "startsWith", (c, a) -> Values.print(a[0]).startsWith(Values.print(a[1])), o, o);
        fn(db, "endsWith", (c, a) -> Values.print(a[0]).endsWith(Values.print(a[1])), o, o);
        fn(db, "equalsIgnoreCase", (c, a) -> Values.print(a[0]).equalsIgnoreCase(Values.print(a[1])), o, o);
    }
}
