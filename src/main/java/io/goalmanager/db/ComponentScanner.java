package io.goalmanager.db;

import io.goalmanager.annotations.Action;
import io.goalmanager.annotations.Condition;
import io.goalmanager.annotations.Effect;
import io.goalmanager.annotations.Observes;
import io.goalmanager.asl.ast.ConditionAtom;
import io.goalmanager.asl.ast.ConditionClause;
import io.goalmanager.asl.ast.EffectSpec;
import io.goalmanager.asl.ast.Observability;
import io.goalmanager.asl.ast.Role;
import io.goalmanager.asl.ast.TypeRef;
import io.goalmanager.fol.Fol;
import io.goalmanager.fol.FolParseException;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;

import java.lang.reflect.Method;
import java.lang.reflect.Modifier;
import java.lang.reflect.Parameter;
import java.lang.reflect.ParameterizedType;
import java.lang.reflect.Type;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * Turns the {@code @Action} methods of a component into primitive entries: roles from the
 * parameter names (so components are compiled with {@code javac -parameters}), conditions and
 * effects from {@code @Condition}/{@code @Effect}, observers from {@code @Observes}.
 */
public final class ComponentScanner {
    /** The entries found, and warnings about methods that could not be used as written. */
    public record Scan(List<PrimitiveEntry> entries, List<String> warnings) {
    }

    private ComponentScanner() {
    }

    /**
     * Scans {@code component}. {@code agent} (may be null) makes the primitives belong to that agent.
     *
     * @throws IllegalArgumentException when an annotation holds a predicate that does not parse
     */
    public static Scan scan(Object component, String agent) {
        List<PrimitiveEntry> entries = new ArrayList<>();
        List<String> warnings = new ArrayList<>();
        Method[] methods = component.getClass().getMethods();
        Arrays.sort(methods, Comparator.comparing(Method::getName).thenComparingInt(Method::getParameterCount));
        boolean warnedNames = false;
        for (Method m : methods) {
            if (!m.isAnnotationPresent(Action.class) || Modifier.isStatic(m.getModifiers())) {
                continue;
            }
            String where = component.getClass().getName() + "." + m.getName();
            Parameter[] params = m.getParameters();
            if (params.length > 0 && !params[0].isNamePresent() && !warnedNames) {
                warnings.add(component.getClass().getName() + " was compiled without -parameters: its roles are named"
                        + " ?arg0, ?arg1, ... and conditions naming ?" + "object will not bind (compile with javac -parameters)");
                warnedNames = true;
            }
            boolean passesContext = params.length > 0 && params[0].getType() == CallContext.class;
            int first = passesContext ? 1 : 0;
            boolean passesActor = params.length > first && params[first].getName().equals("actor");
            List<Role> inputs = new ArrayList<>();
            for (int i = first + (passesActor ? 1 : 0); i < params.length; i++) {
                inputs.add(new Role("?" + params[i].getName(), new TypeRef(params[i].getType(),
                        params[i].getType().getName()), null, null));
            }
            List<Role> returns = m.getReturnType() == void.class ? List.of()
                    : List.of(new Role("?return", new TypeRef(m.getReturnType(), m.getReturnType().getName()), null, null));
            List<ConditionClause> conditions = new ArrayList<>();
            for (Condition c : m.getAnnotationsByType(Condition.class)) {
                List<ConditionAtom> atoms = new ArrayList<>();
                Set<String> observable = Set.of(c.observable());
                Set<String> inferable = Set.of(c.inferable());
                for (String text : c.condition()) {
                    Observability o = observable.contains(text) ? Observability.OBSERVE
                            : inferable.contains(text) ? Observability.INFER : Observability.DEFAULT;
                    atoms.add(new ConditionAtom(parse(text, where), o));
                }
                if (!atoms.isEmpty()) {
                    conditions.add(new ConditionClause(c.type(), atoms));
                }
            }
            List<EffectSpec> effects = new ArrayList<>();
            for (Effect e : m.getAnnotationsByType(Effect.class)) {
                Set<String> observable = Set.of(e.observable());
                Set<String> side = Set.of(e.sideEffect());
                Set<String> all = new LinkedHashSet<>(Arrays.asList(e.effects()));
                all.addAll(side);
                for (String text : all) {
                    effects.add(new EffectSpec(e.type(), parse(text, where),
                            observable.contains(text) ? Observability.OBSERVE : Observability.DEFAULT, side.contains(text)));
                }
            }
            List<Predicate> observes = new ArrayList<>();
            boolean observer = false;
            Observes obs = m.getAnnotation(Observes.class);
            if (obs != null) {
                if (isObserverShape(m)) {
                    observer = true;
                    for (String text : obs.value()) {
                        observes.add(parse(text, where));
                    }
                } else {
                    warnings.add(where + " has @Observes but is not List<Map<Variable,Symbol>> " + m.getName()
                            + "(Term): it is not used as an observer");
                }
            }
            entries.add(new PrimitiveEntry(component, m, inputs, returns, conditions, effects, observes,
                    passesActor, passesContext, observer, agent));
        }
        return new Scan(entries, warnings);
    }

    private static Predicate parse(String text, String where) {
        try {
            return Fol.parsePredicate(text);
        } catch (FolParseException e) {
            throw new IllegalArgumentException(where + ": " + e.getMessage(), e);
        }
    }

    /** {@code List<Map<Variable,Symbol>> name(Term t)} (Term, Predicate or Symbol parameter). */
    static boolean isObserverShape(Method m) {
        if (m.getParameterCount() != 1 || !m.getParameterTypes()[0].isAssignableFrom(Term.class)
                && m.getParameterTypes()[0] != Predicate.class) {
            return false;
        }
        if (!List.class.isAssignableFrom(m.getReturnType())) {
            return false;
        }
        Type t = m.getGenericReturnType();
        if (!(t instanceof ParameterizedType)) {
            return true; // raw List: accepted, checked at run time
        }
        Type element = ((ParameterizedType) t).getActualTypeArguments()[0];
        if (element instanceof ParameterizedType) {
            Type raw = ((ParameterizedType) element).getRawType();
            Type[] kv = ((ParameterizedType) element).getActualTypeArguments();
            return raw == Map.class && kv.length == 2 && kv[0] == Variable.class
                    && (kv[1] == Symbol.class || kv[1] == Term.class || kv[1] == Predicate.class);
        }
        return element == Map.class;
    }
}
