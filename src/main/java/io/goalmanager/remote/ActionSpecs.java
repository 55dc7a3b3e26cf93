package io.goalmanager.remote;

import io.goalmanager.annotations.ConditionType;
import io.goalmanager.asl.ast.ConditionAtom;
import io.goalmanager.asl.ast.ConditionClause;
import io.goalmanager.asl.ast.EffectSpec;
import io.goalmanager.asl.ast.Role;
import io.goalmanager.asl.ast.TypeRef;
import io.goalmanager.db.ActionEntry;
import io.goalmanager.db.PrimitiveEntry;
import io.goalmanager.db.PrimitiveInvoker;
import io.goalmanager.fol.Fol;
import io.goalmanager.fol.FolParseException;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;
import io.goalmanager.remote.proto.ActionSpec;
import io.goalmanager.remote.proto.ConditionKind;
import io.goalmanager.remote.proto.ConditionOption;
import io.goalmanager.remote.proto.EffectType;
import io.goalmanager.remote.proto.Observability;
import io.goalmanager.remote.proto.RoleSpec;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.regex.Pattern;

/**
 * Action Database entries and their announcement on the wire ({@code ActionSpec}): the component
 * side describes its scanned primitives, the Goal Manager side checks an announcement and makes
 * a delegated {@link PrimitiveEntry} of it.
 */
final class ActionSpecs {
    private static final Pattern NAME = Pattern.compile("[A-Za-z_][A-Za-z0-9_]*");
    private static final Pattern ROLE = Pattern.compile("\\?[A-Za-z_][A-Za-z0-9_]*");
    /** Types a value on the wire can be converted to; other names are any value. */
    private static final Map<String, Class<?>> TYPES = Map.ofEntries(
            Map.entry("int", int.class), Map.entry("long", long.class), Map.entry("double", double.class),
            Map.entry("float", float.class), Map.entry("boolean", boolean.class), Map.entry("short", short.class),
            Map.entry("byte", byte.class), Map.entry("char", char.class),
            Map.entry("java.lang.Integer", Integer.class), Map.entry("java.lang.Long", Long.class),
            Map.entry("java.lang.Double", Double.class), Map.entry("java.lang.Float", Float.class),
            Map.entry("java.lang.Boolean", Boolean.class), Map.entry("java.lang.Short", Short.class),
            Map.entry("java.lang.Byte", Byte.class), Map.entry("java.lang.Character", Character.class),
            Map.entry("java.lang.Number", Number.class), Map.entry("java.lang.String", String.class),
            Map.entry("String", String.class), Map.entry("java.lang.Object", Object.class),
            Map.entry("io.goalmanager.fol.Symbol", Symbol.class), Map.entry("Symbol", Symbol.class),
            Map.entry("io.goalmanager.fol.Term", Term.class), Map.entry("Term", Term.class),
            Map.entry("io.goalmanager.fol.Predicate", Predicate.class), Map.entry("Predicate", Predicate.class),
            Map.entry("io.goalmanager.fol.Variable", Variable.class), Map.entry("Variable", Variable.class),
            Map.entry("java.util.List", List.class), Map.entry("java.util.Map", Map.class));

    private ActionSpecs() {
    }

    // ------------------------------------------------------------------ component side

    /** The announcement of a scanned primitive. */
    static ActionSpec describe(ActionEntry e, boolean suspendable) {
        ActionSpec.Builder b = ActionSpec.newBuilder().setName(e.getName())
                .setDescription(e.getDescription() == null ? "" : e.getDescription())
                .setBenefit(e.getBenefit()).setCost(e.getCost()).setTimeoutMillis(e.getTimeout())
                .addAllLocks(e.getLocks()).setSuspendable(suspendable);
        for (Role r : e.getInputs()) {
            b.addInputs(role(r));
        }
        for (Role r : e.getReturns()) {
            b.addReturns(role(r));
        }
        for (ConditionClause c : e.getConditions()) {
            io.goalmanager.remote.proto.ConditionClause.Builder cb = io.goalmanager.remote.proto.ConditionClause
                    .newBuilder().setKind(kind(c.kind()));
            for (ConditionAtom a : c.options()) {
                cb.addOptions(ConditionOption.newBuilder().setPredicate(a.predicate().toString())
                        .setObservability(observability(a.observability())));
            }
            b.addConditions(cb);
        }
        for (EffectSpec f : e.getEffects()) {
            b.addEffects(io.goalmanager.remote.proto.EffectSpec.newBuilder().setType(effectType(f.type()))
                    .setPredicate(f.predicate().toString()).setObservability(observability(f.observability()))
                    .setSideEffect(f.sideEffect()));
        }
        for (Predicate p : e.getObserves()) {
            b.addObserves(p.toString());
        }
        return b.build();
    }

    private static RoleSpec role(Role r) {
        return RoleSpec.newBuilder().setName(r.name()).setType(r.type().toString())
                .setSemanticType(r.semanticType() == null ? "" : r.semanticType()).build();
    }

    private static ConditionKind kind(ConditionType t) {
        switch (t) {
            case OVERALL:
                return ConditionKind.CONDITION_OVERALL;
            case OBLIGATION:
                return ConditionKind.CONDITION_OBLIGATION;
            default:
                return ConditionKind.CONDITION_PRE;
        }
    }

    private static Observability observability(io.goalmanager.asl.ast.Observability o) {
        switch (o) {
            case OBSERVE:
                return Observability.OBSERVABILITY_OBSERVE;
            case INFER:
                return Observability.OBSERVABILITY_INFER;
            default:
                return Observability.OBSERVABILITY_DEFAULT;
        }
    }

    private static EffectType effectType(io.goalmanager.annotations.EffectType t) {
        switch (t) {
            case ALWAYS:
                return EffectType.EFFECT_ALWAYS;
            case FAILURE:
                return EffectType.EFFECT_FAILURE;
            case NONPERF:
                return EffectType.EFFECT_NONPERF;
            default:
                return EffectType.EFFECT_SUCCESS;
        }
    }

    // ------------------------------------------------------------------ Goal Manager side

    /**
     * The delegated entry for an announcement; warnings (a usable announcement with a problem) go
     * to {@code warnings}.
     *
     * @param index where the action is in the Hello (for messages)
     * @throws IllegalArgumentException with a precise message when the announcement is unusable
     */
    static PrimitiveEntry entry(ActionSpec s, int index, String source, String agent, PrimitiveInvoker invoker,
                                List<String> warnings) {
        String where = "action #" + index + (s.getName().isEmpty() ? "" : " " + s.getName());
        if (!NAME.matcher(s.getName()).matches()) {
            throw new IllegalArgumentException(where + ": the name must be an identifier, got \"" + s.getName() + "\"");
        }
        List<Role> inputs = roles(s.getInputsList(), where);
        List<Role> returns = roles(s.getReturnsList(), where);
        List<ConditionClause> conditions = new ArrayList<>();
        for (int i = 0; i < s.getConditionsCount(); i++) {
            io.goalmanager.remote.proto.ConditionClause c = s.getConditions(i);
            if (c.getOptionsCount() == 0) {
                throw new IllegalArgumentException(where + ": condition clause #" + i + " has no predicate");
            }
            List<ConditionAtom> atoms = new ArrayList<>();
            for (ConditionOption o : c.getOptionsList()) {
                atoms.add(new ConditionAtom(predicate(o.getPredicate(), where + ": condition"),
                        observability(o.getObservability(), where)));
            }
            conditions.add(new ConditionClause(conditionType(c.getKind(), where), atoms));
        }
        List<EffectSpec> effects = new ArrayList<>();
        for (io.goalmanager.remote.proto.EffectSpec f : s.getEffectsList()) {
            effects.add(new EffectSpec(effectType(f.getType(), where), predicate(f.getPredicate(), where + ": effect"),
                    observability(f.getObservability(), where), f.getSideEffect()));
        }
        List<Predicate> observes = new ArrayList<>();
        for (String o : s.getObservesList()) {
            observes.add(predicate(o, where + ": observes"));
        }
        if (!observes.isEmpty() && inputs.size() != 1) {
            warnings.add(where + " observes " + observes + " but has " + inputs.size()
                    + " inputs instead of one (the predicate): it is not used as an observer");
            observes.clear();
        }
        if (s.getBenefit() < 0 || s.getCost() < 0 || Double.isNaN(s.getBenefit()) || Double.isNaN(s.getCost())) {
            throw new IllegalArgumentException(where + ": benefit and cost must be numbers >= 0");
        }
        return new PrimitiveEntry(s.getName(), s.getDescription().isEmpty() ? null : s.getDescription(), inputs, returns,
                conditions, effects, s.getBenefit(), s.getCost(), s.getTimeoutMillis(), s.getLocksList(), observes,
                source, agent, invoker);
    }

    private static List<Role> roles(List<RoleSpec> specs, String where) {
        List<Role> out = new ArrayList<>();
        for (RoleSpec r : specs) {
            if (!ROLE.matcher(r.getName()).matches()) {
                throw new IllegalArgumentException(where + ": role names are ?identifier, got \"" + r.getName() + "\"");
            }
            String written = r.getType().isEmpty() ? "java.lang.Object" : r.getType();
            out.add(new Role(r.getName(), new TypeRef(TYPES.getOrDefault(written, Object.class), written),
                    r.getSemanticType().isEmpty() ? null : r.getSemanticType(), null));
        }
        return out;
    }

    private static Predicate predicate(String text, String where) {
        try {
            return Fol.parsePredicate(text);
        } catch (FolParseException e) {
            throw new IllegalArgumentException(where + " \"" + text + "\" does not parse: " + e.getMessage(), e);
        }
    }

    private static ConditionType conditionType(ConditionKind k, String where) {
        switch (k) {
            case CONDITION_PRE:
                return ConditionType.PRE;
            case CONDITION_OVERALL:
                return ConditionType.OVERALL;
            case CONDITION_OBLIGATION:
                return ConditionType.OBLIGATION;
            default:
                throw new IllegalArgumentException(where + ": unknown condition kind " + k);
        }
    }

    private static io.goalmanager.asl.ast.Observability observability(Observability o, String where) {
        switch (o) {
            case OBSERVABILITY_DEFAULT:
                return io.goalmanager.asl.ast.Observability.DEFAULT;
            case OBSERVABILITY_OBSERVE:
                return io.goalmanager.asl.ast.Observability.OBSERVE;
            case OBSERVABILITY_INFER:
                return io.goalmanager.asl.ast.Observability.INFER;
            default:
                throw new IllegalArgumentException(where + ": unknown observability " + o);
        }
    }

    private static io.goalmanager.annotations.EffectType effectType(EffectType t, String where) {
        switch (t) {
            case EFFECT_SUCCESS:
                return io.goalmanager.annotations.EffectType.SUCCESS;
            case EFFECT_ALWAYS:
                return io.goalmanager.annotations.EffectType.ALWAYS;
            case EFFECT_FAILURE:
                return io.goalmanager.annotations.EffectType.FAILURE;
            case EFFECT_NONPERF:
                return io.goalmanager.annotations.EffectType.NONPERF;
            default:
                throw new IllegalArgumentException(where + ": unknown effect type " + t);
        }
    }
}
