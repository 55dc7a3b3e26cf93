package io.goalmanager.db;

import io.goalmanager.asl.ast.ConditionClause;
import io.goalmanager.asl.ast.EffectSpec;
import io.goalmanager.asl.ast.Role;
import io.goalmanager.fol.Predicate;

import java.lang.reflect.Method;
import java.util.List;

/** An action primitive: an {@code @Action} method of a registered component. */
public final class PrimitiveEntry extends ActionEntry {
    private final Object component;
    private final Method method;
    private final boolean passesActor;
    private final boolean passesContext;
    private final boolean observer;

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
    }

    /** The object whose method is called. */
    public Object getComponent() {
        return component;
    }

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
