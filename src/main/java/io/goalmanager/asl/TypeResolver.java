package io.goalmanager.asl;

import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;

/**
 * Resolves the type names of a script to classes: primitives, {@code java.lang} simple names,
 * imports and their aliases, fully qualified names, the project's own types without import
 * ({@code Symbol}, {@code Predicate}, {@code ActionStatus}, ...), and the DIARC package names
 * {@code com.fol}, {@code com.action}, {@code edu.tufts.hrilab.fol}, {@code edu.tufts.hrilab.action}
 * as aliases of the project's packages.
 */
public final class TypeResolver {
    private static final Map<String, Class<?>> PRIMITIVES = Map.of(
            "int", int.class, "long", long.class, "double", double.class, "float", float.class,
            "boolean", boolean.class, "short", short.class, "byte", byte.class, "char", char.class);

    /** Packages searched for a simple name without import, after java.lang. */
    private static final List<String> OWN_PACKAGES = List.of(
            "io.goalmanager.fol.", "io.goalmanager.action.", "io.goalmanager.goal.", "io.goalmanager.", "io.goalmanager.state.",
            "io.goalmanager.db.", "io.goalmanager.selector.", "io.goalmanager.belief.",
            "io.goalmanager.execution.");

    private static final List<String> ALIASED_PREFIXES = List.of(
            "edu.tufts.hrilab.fol.", "edu.tufts.hrilab.action.", "com.fol.", "com.action.");

    /**
     * DIARC core classes whose counterpart here has another name (after the package prefix
     * {@code edu.tufts.hrilab.} or {@code com.}); the others keep their simple names
     * ({@code action.goal.GoalStatus} is {@code io.goalmanager.goal.GoalStatus}).
     */
    private static final Map<String, String> RENAMED = Map.of(
            "action.justification.Justification", "io.goalmanager.fol.Justification",
            "action.justification.ConditionJustification", "io.goalmanager.fol.Justification",
            "action.justification.AndJustification", "io.goalmanager.fol.Justification",
            "action.justification.OrJustification", "io.goalmanager.fol.Justification",
            "fol.Constant", "io.goalmanager.fol.Symbol",
            "action.db.ActionDBEntry", "io.goalmanager.db.ActionEntry",
            "action.util.Utilities", "io.goalmanager.operators.ScriptVariables");

    private final ClassLoader classLoader;
    private final Map<String, Class<?>> imports = new HashMap<>();
    private final Map<String, Optional<Class<?>>> cache;

    /** A resolver of its own: names are looked up once per resolver. */
    public TypeResolver(ClassLoader classLoader) {
        this(classLoader, new HashMap<>());
    }

    /**
     * A resolver sharing {@code cache} with others that use the same class loader, so that each
     * name is looked up once, not once per script (a failed {@code Class.forName} is slow). The
     * cache holds only what does not depend on a script's imports; it must be thread-safe when the
     * resolvers sharing it run in several threads.
     */
    public TypeResolver(ClassLoader classLoader, Map<String, Optional<Class<?>>> cache) {
        this.classLoader = classLoader;
        this.cache = cache;
    }

    /** Adds an import; returns false when the class does not exist. */
    public boolean addImport(String qualifiedName, String alias) {
        // a dotted name resolves alike through resolve(), which caches it
        Class<?> c = qualifiedName.indexOf('.') >= 0 ? resolve(qualifiedName) : resolveQualified(qualifiedName);
        if (c == null) {
            return false;
        }
        String key = alias != null ? alias : qualifiedName.substring(qualifiedName.lastIndexOf('.') + 1);
        imports.put(key, c);
        return true;
    }

    /** The class a type name denotes, or null when it is unknown. */
    public Class<?> resolve(String name) {
        Class<?> c = imports.get(name);
        if (c != null) {
            return c;
        }
        Optional<Class<?>> known = cache.get(name);
        if (known != null) {
            return known.orElse(null);
        }
        c = PRIMITIVES.get(name);
        if (c == null) {
            if (name.indexOf('.') < 0) {
                c = load("java.lang." + name);
                for (int i = 0; c == null && i < OWN_PACKAGES.size(); i++) {
                    c = load(OWN_PACKAGES.get(i) + name);
                }
                if (c == null) {
                    c = load(name);
                }
            } else {
                c = resolveQualified(name);
            }
        }
        cache.put(name, Optional.ofNullable(c));
        return c;
    }

    private Class<?> resolveQualified(String name) {
        Class<?> c = loadNested(name);
        if (c != null) {
            return c;
        }
        String renamed = RENAMED.get(name.startsWith("edu.tufts.hrilab.") ? name.substring("edu.tufts.hrilab.".length())
                : name.startsWith("com.") ? name.substring("com.".length()) : name);
        if (renamed != null) {
            return load(renamed);
        }
        for (String prefix : ALIASED_PREFIXES) {
            if (name.startsWith(prefix)) {
                String rest = name.substring(prefix.length());
                String base = prefix.contains("fol") ? "io.goalmanager.fol." : "io.goalmanager.";
                c = loadNested(base + rest);
                if (c == null) {
                    String simple = rest.substring(rest.lastIndexOf('.') + 1);
                    for (int i = 0; c == null && i < OWN_PACKAGES.size(); i++) {
                        c = load(OWN_PACKAGES.get(i) + simple);
                    }
                }
                return c;
            }
        }
        return null;
    }

    /** True for a name in DIARC's core packages (its FOL and Goal Manager), which this project mirrors. */
    public static boolean isDiarcCoreName(String name) {
        for (String prefix : ALIASED_PREFIXES) {
            if (name.startsWith(prefix)) {
                return true;
            }
        }
        return false;
    }

    /**
     * Why a class named by a script cannot be had, and what to do: for a DIARC core class, that this
     * Goal Manager has no counterpart; otherwise how to put it on the class path.
     */
    public static String missingClassAdvice(String name) {
        if (isDiarcCoreName(name)) {
            return "a DIARC class this Goal Manager has no counterpart for";
        }
        if (name.startsWith("java.")) {
            return "the Java platform has no such class";
        }
        return "not on the class path: add its jar or folder to GOAL_MANAGER_CLASSPATH, where -component"
                + " classes come from too";
    }

    /** Loads {@code a.b.C.D} also as the nested class {@code a.b.C$D}. */
    private Class<?> loadNested(String name) {
        Class<?> c = load(name);
        String n = name;
        while (c == null && n.lastIndexOf('.') > 0) {
            int dot = n.lastIndexOf('.');
            n = n.substring(0, dot) + '$' + n.substring(dot + 1);
            c = load(n);
        }
        return c;
    }

    private Class<?> load(String name) {
        try {
            return Class.forName(name, false, classLoader);
        } catch (ClassNotFoundException | LinkageError e) {
            return null;
        }
    }
}
