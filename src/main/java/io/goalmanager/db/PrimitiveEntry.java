package io.goalmanager.db;

import io.goalmanager.asl.ast.ConditionClause;
import io.goalmanager.asl.ast.EffectSpec;
import io.goalmanager.asl.ast.Role;
import io.goalmanager.fol.Predicate;

import java.lang.reflect.Method;
import java.util.List;

/**
 * An action primitive: an {@code @Action} method of a registered component, or a primitive whose
 * invocation is delegated to a {@link PrimitiveInvoker} (a component in another process).
 */
public final class PrimitiveEntry extends ActionEntry {
    private final Object component;
    private final Method method;
    private final boolean passesActor;
    private final boolean passesContext;
    private final boolean observer;
    private final PrimitiveInvoker invoker;

    public PrimitiveEntry(Object component, Method method, List<Role> inputs, List<Role> returns,
                          List<ConditionClause> conditions, List<EffectSpec> effects, List<Predicate> observes,
                          boolean passesActor, boolean passesContext, boolean observer, String agent) {
        super(method.getName(), null, inputs, returns, conditions, effects, 0.0, 0.0, 0.0, 1.0, 0L, List.of(),
                observes, List.of(), component.getClass().getName(), agent);
        this.component = component;
        this.method = method;
        this.passesActor = passesActor;
        this.passesContext = passesContext;
        this.observer = observer;
        this.invoker = null;
    }

    /**
     * A primitive whose calls go to {@code invoker}: it has no Java method ({@link #getMethod()} and
     * {@link #getComponent()} are null), and is an observer when {@code observes} is not empty.
     *
     * @param source where it comes from (shown as the entry's source)
     * @param agent  the agent it belongs to, or null for a generic primitive
     */
    public PrimitiveEntry(String name, String description, List<Role> inputs, List<Role> returns,
                          List<ConditionClause> conditions, List<EffectSpec> effects, double benefit, double cost,
                          long timeout, List<String> locks, List<Predicate> observes, String source, String agent,
                          PrimitiveInvoker invoker) {
        super(name, description, inputs, returns, conditions, effects, benefit, cost, 0.0, 1.0, timeout, locks,
                observes, List.of(), source, agent);
        this.component = null;
        this.method = null;
        this.passesActor = false;
        this.passesContext = false;
        this.observer = !observes.isEmpty();
        this.invoker = java.util.Objects.requireNonNull(invoker, "invoker");
    }

    /** The invoker of a delegated primitive, or null for a Java method of this process. */
    public PrimitiveInvoker getInvoker() {
        return invoker;
    }

    /** The object whose method is called (null for a delegated primitive). */
    public Object getComponent() {
        return component;
    }

    /** The method called (null for a delegated primitive). */
    public Method getMethod() {
        return method;
    }

    /** True when the method's first parameter, named {@code actor}, receives the actor. */
    public boolean passesActor() {
        return passesActor;
    }

    /**
     * True when the method's first parameter is a {@link CallContext}: it runs on the goal's thread,
     * also in simulations.
     */
    public boolean passesContext() {
        return passesContext;
    }

    /** True when the method is an observer ({@code List<Map<Variable,Symbol>> m(Term)}). */
    public boolean isObserver() {
        return observer;
    }

    @Override
    public boolean isPrimitive() {
        return true;
    }
}
