package io.goalmanager.asl;

import io.goalmanager.asl.ASLParser.ImportDeclContext;
import io.goalmanager.asl.ASLParser.JavaTypeContext;
import io.goalmanager.asl.ast.TypeRef;

import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;

/**
 * The Java types a script names, resolved through its imports. An unknown class is a warning,
 * not an error (DIARC logs it and loads the script).
 */
final class TypeBuilder {
    /** Packages whose classes an unknown simple type name most likely meant. */
    private static final List<String> HINT_PACKAGES = List.of("java.util.", "java.util.concurrent.", "java.io.");

    private final LoadContext ctx;
    private final TypeResolver types;
    /** Names an import could not resolve (simple name or alias -> the full name). */
    private final Map<String, String> failedImports = new HashMap<>();

    TypeBuilder(LoadContext ctx, ClassLoader classLoader, Map<String, Optional<Class<?>>> cache) {
        this.ctx = ctx;
        this.types = new TypeResolver(classLoader, cache);
    }

    void imports(List<ImportDeclContext> imports) {
        for (ImportDeclContext imp : imports) {
            String name = imp.qualifiedName().getText();
            String alias = imp.ident() == null ? null : imp.ident().getText();
            if (!types.addImport(name, alias)) {
                // DIARC logs this and goes on; so does this loader: the warning says how to supply
                // the class, and the uses of the name are not reported again
                ctx.warning(imp.qualifiedName().getStart(), "unknown class '" + name + "' in import: "
                        + TypeResolver.missingClassAdvice(name) + "; variables of this type hold any value");
                failedImports.put(alias != null ? alias : name.substring(name.lastIndexOf('.') + 1), name);
            }
        }
    }

    /**
     * The type of a declaration. An unknown class is a warning, not an error (DIARC logs it and
     * loads the script): the type is then Object, so the variable holds any value, and only a
     * step that really needs the class (op:newObject of it) fails, when it runs.
     */
    TypeRef type(JavaTypeContext t) {
        String name = t.qualifiedName().getText();
        Class<?> c = types.resolve(name);
        String missing = null;
        if (c == null) {
            missing = failedImports.get(name);
            if (missing == null) {
                missing = name;
                ctx.warning(t.getStart(), "unknown type '" + name + "'" + hintFor(name)
                        + "; variables of this type hold any value");
            }
            c = Object.class;
        }
        if (t.typeArgs() != null) {
            for (JavaTypeContext arg : t.typeArgs().javaType()) {
                type(arg);
            }
        }
        int dims = t.LBRACK().size();
        for (int i = 0; i < dims; i++) {
            c = c.arrayType();
        }
        return missing == null ? new TypeRef(c, t.getText()) : new TypeRef(c, t.getText(), missing);
    }

    private String hintFor(String name) {
        if (name.indexOf('.') >= 0) {
            return ": " + TypeResolver.missingClassAdvice(name);
        }
        if (!Character.isUpperCase(name.charAt(0))) {
            return "";
        }
        for (String pkg : HINT_PACKAGES) {
            if (types.resolve(pkg + name) != null) {
                return " (import " + pkg + name + ", or write the full name)";
            }
        }
        return " (import it, or write its full name with the package)";
    }
}
