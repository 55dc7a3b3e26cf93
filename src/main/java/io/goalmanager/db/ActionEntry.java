package io.goalmanager.db;

import io.goalmanager.annotations.ConditionType;
import io.goalmanager.annotations.EffectType;
import io.goalmanager.asl.ast.ConditionClause;
import io.goalmanager.asl.ast.EffectSpec;
import io.goalmanager.asl.ast.InterruptHook;
import io.goalmanager.asl.ast.Role;
import io.goalmanager.fol.Predicate;

import java.util.ArrayList;
import java.util.List;

/**
 * An entry of the Action Database: an action script or an action primitive, with its signature,
 * conditions, effects and the settings the Action Selector and the interpreter use.
 */
public abstract class ActionEntry {
    private final String name;
    private final String description;
    private final List<Role> inputs;
    private final List<Role> returns;
    private final List<ConditionClause> conditions;
    private final List<EffectSpec> effects;
    private final double benefit;
    private final double cost;
    private final double minUrgency;
    private final double maxUrgency;
    private final long timeout;
    private final List<String> locks;
    private final List<Predicate> observes;
    private final List<InterruptHook> hooks;
    private final String source;
    private final String agent;
    private final int requiredInputs;
    private volatile long order;

    protected ActionEntry(String name, String description, List<Role> inputs, List<Role> returns,
                          List<ConditionClause> conditions, List<EffectSpec> effects, double benefit, double cost,
                          double minUrgency, double maxUrgency, long timeout, List<String> locks,
                          List<Predicate> observes, List<InterruptHook> hooks, String source, String agent) {
        this.name = name;
        this.description = description;
        this.inputs = List.copyOf(inputs);
        this.returns = List.copyOf(returns);
        this.conditions = List.copyOf(conditions);
        this.effects = List.copyOf(effects);
        this.benefit = benefit;
        this.cost = cost;
        this.minUrgency = minUrgency;
        this.maxUrgency = maxUrgency;
        this.timeout = timeout;
        this.locks = List.copyOf(locks);
        this.observes = List.copyOf(observes);
        this.hooks = List.copyOf(hooks);
        this.source = source;
        this.agent = agent;
        int required = inputs.size();
        while (required > 0 && inputs.get(required - 1).hasDefault()) {
            required--;
        }
        this.requiredInputs = required;
    }

    public String getName() {
        return name;
    }

    /** The description written in brackets after the name, or null. */
    public String getDescription() {
        return description;
    }

    /** The input roles, without the implicit {@code ?actor}. */
    public List<Role> getInputs() {
        return inputs;
    }

    public List<Role> getReturns() {
        return returns;
    }

    public List<ConditionClause> getConditions() {
        return conditions;
    }

    public List<ConditionClause> getConditions(ConditionType kind) {
        List<ConditionClause> out = new ArrayList<>();
        for (ConditionClause c : conditions) {
            if (c.kind() == kind) {
                out.add(c);
            }
        }
        return out;
    }

    public List<EffectSpec> getEffects() {
        return effects;
    }

    public List<EffectSpec> getEffects(EffectType type) {
        List<EffectSpec> out = new ArrayList<>();
        for (EffectSpec e : effects) {
            if (e.type() == type) {
                out.add(e);
            }
        }
        return out;
    }

    /** The post-conditions: success and always effects that are not side effects. */
    public List<Predicate> getPostConditions() {
        List<Predicate> out = new ArrayList<>();
        for (EffectSpec e : effects) {
            if (!e.sideEffect() && (e.type() == EffectType.SUCCESS || e.type() == EffectType.ALWAYS)) {
                out.add(e.predicate());
            }
        }
        return out;
    }

    public double getBenefit() {
        return benefit;
    }

    public double getCost() {
        return cost;
    }

    public double getMinUrgency() {
        return minUrgency;
    }

    public double getMaxUrgency() {
        return maxUrgency;
    }

    /** Milliseconds the action may run, 0 for no limit. */
    public long getTimeout() {
        return timeout;
    }

    public List<String> getLocks() {
        return locks;
    }

    /** The predicates this action can observe (it is an observer when not empty). */
    public List<Predicate> getObserves() {
        return observes;
    }

    public List<InterruptHook> getHooks() {
        return hooks;
    }

    /** Where the entry comes from: a script file, or a component class. */
    public String getSource() {
        return source;
    }

    /** The agent this entry belongs to (group {@code agent:NAME}), or null for a generic entry. */
    public String getAgent() {
        return agent;
    }

    /** Inputs a caller must give (the rest have defaults). */
    public int getRequiredInputs() {
        return requiredInputs;
    }

    /** True when a call with {@code arity} arguments fits this entry. */
    public boolean accepts(int arity) {
        return arity >= requiredInputs && arity <= inputs.size();
    }

    /** Position in load order (first loaded first), set by the database. */
    public long getOrder() {
        return order;
    }

    void setOrder(long order) {
        this.order = order;
    }

    public abstract boolean isPrimitive();

    /** {@code name(?actor,?a,?b)}. */
    public String getSignature() {
        StringBuilder sb = new StringBuilder(name).append("(?actor");
        for (Role r : inputs) {
            sb.append(',').append(r.name());
        }
        return sb.append(')').toString();
    }

    @Override
    public String toString() {
        return getSignature() + (agent == null ? "" : "@agent:" + agent) + " from " + source;
    }
}
