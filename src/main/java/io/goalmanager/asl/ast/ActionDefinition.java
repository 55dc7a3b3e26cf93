package io.goalmanager.asl.ast;

import io.goalmanager.annotations.ConditionType;
import io.goalmanager.annotations.EffectType;
import io.goalmanager.fol.Predicate;

import java.util.ArrayList;
import java.util.List;

/**
 * An action script as loaded from ASL, fully parsed: signature, settings, conditions, effects,
 * locks, observations, interrupt hooks, recovery and the body. Settings that were not written are
 * null (see the accessors with defaults). Two definitions are equal when they say the same thing,
 * wherever they were written.
 */
public record ActionDefinition(
        String name,
        String description,
        List<Role> inputs,
        List<Role> returns,
        Double benefit,
        Double cost,
        Double minUrgency,
        Double maxUrgency,
        Long timeout,
        List<ConditionClause> conditions,
        List<EffectSpec> effects,
        List<String> locks,
        List<Predicate> observes,
        List<InterruptHook> hooks,
        List<RecoveryField> recovery,
        Block body,
        Pos pos) {

    public ActionDefinition {
        inputs = List.copyOf(inputs);
        returns = List.copyOf(returns);
        conditions = List.copyOf(conditions);
        effects = List.copyOf(effects);
        locks = List.copyOf(locks);
        observes = List.copyOf(observes);
        hooks = List.copyOf(hooks);
        recovery = List.copyOf(recovery);
    }

    public double benefitOrDefault() {
        return benefit == null ? 0.0 : benefit;
    }

    public double costOrDefault() {
        return cost == null ? 0.0 : cost;
    }

    /** Timeout in milliseconds; 0 means none. */
    public long timeoutOrDefault() {
        return timeout == null ? 0L : timeout;
    }

    public List<ConditionClause> conditions(ConditionType kind) {
        List<ConditionClause> out = new ArrayList<>();
        for (ConditionClause c : conditions) {
            if (c.kind() == kind) {
                out.add(c);
            }
        }
        return out;
    }

    public List<EffectSpec> effects(EffectType type) {
        List<EffectSpec> out = new ArrayList<>();
        for (EffectSpec e : effects) {
            if (e.type() == type) {
                out.add(e);
            }
        }
        return out;
    }

    /** The signature as DIARC writes it: {@code name(?actor,?a,?b)}. */
    public String signature() {
        StringBuilder sb = new StringBuilder(name).append("(?actor");
        for (Role r : inputs) {
            sb.append(',').append(r.name());
        }
        return sb.append(')').toString();
    }
}
