package io.goalmanager.asl;

import io.goalmanager.annotations.ConditionType;
import io.goalmanager.annotations.EffectType;
import io.goalmanager.asl.ASLParser.ActionDefContext;
import io.goalmanager.asl.ASLParser.ConditionContext;
import io.goalmanager.asl.ASLParser.ConditionItemContext;
import io.goalmanager.asl.ASLParser.ConditionKindContext;
import io.goalmanager.asl.ASLParser.ConditionsBlockContext;
import io.goalmanager.asl.ASLParser.EffectContext;
import io.goalmanager.asl.ASLParser.EffectKindContext;
import io.goalmanager.asl.ASLParser.HookContext;
import io.goalmanager.asl.ASLParser.IdentContext;
import io.goalmanager.asl.ASLParser.ItemContext;
import io.goalmanager.asl.ASLParser.ObserveFlagContext;
import io.goalmanager.asl.ASLParser.OrBlockContext;
import io.goalmanager.asl.ASLParser.PredicateContext;
import io.goalmanager.asl.ASLParser.RecoveryFieldContext;
import io.goalmanager.asl.ASLParser.RoleContext;
import io.goalmanager.asl.ASLParser.RoleListContext;
import io.goalmanager.asl.ASLParser.RoleNameContext;
import io.goalmanager.asl.ASLParser.ScriptContext;
import io.goalmanager.asl.ASLParser.SettingContext;
import io.goalmanager.asl.ASLParser.ValueContext;
import io.goalmanager.asl.LoadContext.TypedName;
import io.goalmanager.asl.ast.ActionDefinition;
import io.goalmanager.asl.ast.Block;
import io.goalmanager.asl.ast.CallKind;
import io.goalmanager.asl.ast.ConditionAtom;
import io.goalmanager.asl.ast.ConditionClause;
import io.goalmanager.asl.ast.EffectSpec;
import io.goalmanager.asl.ast.Expr;
import io.goalmanager.asl.ast.InterruptHook;
import io.goalmanager.asl.ast.Observability;
import io.goalmanager.asl.ast.RecoveryField;
import io.goalmanager.asl.ast.Role;
import io.goalmanager.asl.ast.Stmt;
import io.goalmanager.asl.ast.TypeRef;
import io.goalmanager.fol.Predicate;
import org.antlr.v4.runtime.Token;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

import static io.goalmanager.asl.Suggestions.didYouMean;

/**
 * Builds the definitions of one script file: the actions with their roles, settings, conditions,
 * effects, locks, observations, interrupt hooks, recovery fields and bodies.
 */
final class DefinitionBuilder {
    private static final Set<String> SETTINGS = Set.of("benefit", "cost", "minurg", "maxurg", "timeout");
    private static final List<String> CONDITION_KINDS = List.of("pre", "overall", "obligation");
    private static final List<String> EFFECT_TYPES = List.of("always", "success", "failure", "nonperf");

    private final LoadContext ctx;
    private final TypeBuilder types;
    private final ExpressionBuilder exprs;
    private final StatementBuilder statements;

    DefinitionBuilder(LoadContext ctx, TypeBuilder types, ExpressionBuilder exprs, StatementBuilder statements) {
        this.ctx = ctx;
        this.types = types;
        this.exprs = exprs;
        this.statements = statements;
    }

    List<ActionDefinition> script(ScriptContext script) {
        types.imports(script.importDecl());
        List<ActionDefinition> defs = new ArrayList<>();
        Map<String, Token> seen = new HashMap<>();
        for (ActionDefContext a : script.actionDef()) {
            ActionDefinition d = action(a);
            if (d == null) {
                continue;
            }
            String key = d.name() + "/" + d.inputs().size();
            Token first = seen.putIfAbsent(key, a.ident().getStart());
            if (first != null) {
                ctx.error(a.ident(), "action " + d.name() + " with " + d.inputs().size()
                        + " argument(s) is defined twice in this file (first at line " + first.getLine() + ")");
            }
            defs.add(d);
        }
        return defs;
    }

    // ------------------------------------------------------------------ actions

    private ActionDefinition action(ActionDefContext a) {
        ctx.startAction();
        String name = a.ident().getText();
        String description = a.description() == null ? null
                : AslStrings.unescape(AslStrings.stripQuotes(a.description().STRING().getText()));
        Set<String> roleNames = new HashSet<>();
        List<Role> returns = roles(a.outs, roleNames, true);
        List<Role> inputs = roles(a.ins, roleNames, false);
        Map<String, Double> settings = new HashMap<>();
        List<ConditionClause> conditions = new ArrayList<>();
        List<EffectSpec> effects = new ArrayList<>();
        List<String> locks = new ArrayList<>();
        List<Predicate> observes = new ArrayList<>();
        List<InterruptHook> hooks = new ArrayList<>();
        List<RecoveryField> recovery = new ArrayList<>();
        List<Stmt> body = new ArrayList<>();
        for (ItemContext item : a.body().item()) {
            if (item.setting() != null) {
                setting(item.setting(), settings);
            } else if (item.conditionsBlock() != null) {
                conditions(item.conditionsBlock(), conditions);
            } else if (item.effectsBlock() != null) {
                for (EffectContext e : item.effectsBlock().effect()) {
                    EffectType type = effectType(e.effectKind());
                    Predicate p = exprs.predicate(e.predicate());
                    if (type != null) {
                        effects.add(new EffectSpec(type, p, observability(e.observeFlag()), false));
                    }
                }
            } else if (item.locksDecl() != null) {
                for (IdentContext id : item.locksDecl().ident()) {
                    locks.add(id.getText());
                }
            } else if (item.observesDecl() != null) {
                for (PredicateContext p : item.observesDecl().predicate()) {
                    observes.add(exprs.predicate(p));
                }
            } else if (item.interruptsBlock() != null) {
                for (HookContext h : item.interruptsBlock().hook()) {
                    hooks.add(hook(h));
                }
            } else if (item.recoveryBlock() != null) {
                for (RecoveryFieldContext f : item.recoveryBlock().recoveryField()) {
                    List<Expr> values = new ArrayList<>();
                    for (ValueContext v : f.value()) {
                        values.add(exprs.value(v));
                    }
                    recovery.add(new RecoveryField(f.ident().getText(), values));
                }
            } else if (item.statement() != null) {
                Stmt s = statements.statement(item.statement());
                if (s != null) {
                    body.add(s);
                }
            } else {
                throw new IllegalStateException("no definition builder for the item " + item.getText());
            }
        }
        ctx.endAction();
        Double timeout = settings.get("timeout");
        return new ActionDefinition(name, description, inputs, returns, settings.get("benefit"),
                settings.get("cost"), settings.get("minurg"), settings.get("maxurg"),
                timeout == null ? null : timeout.longValue(), conditions, effects, locks, observes, hooks,
                recovery, new Block(body), ctx.pos(a));
    }

    private List<Role> roles(RoleListContext list, Set<String> names, boolean returns) {
        List<Role> out = new ArrayList<>();
        if (list == null) {
            return out;
        }
        for (RoleContext r : list.role()) {
            TypeRef type = types.type(r.javaType());
            RoleNameContext rn = r.roleName();
            String name;
            String semType = null;
            if (rn.LVAR() != null) {
                ctx.error(rn, "a role is named ?name, not " + rn.getText() + " (! marks local variables)");
                continue;
            }
            if (rn.GVAR() != null) {
                TypedName n = TypedName.of(rn.GVAR().getText());
                name = n.name();
                semType = n.semanticType();
            } else {
                name = "?" + rn.getText();
            }
            if (name.equals("?actor")) {
                if (!returns && out.isEmpty() && !names.contains("?actor")) {
                    names.add(name);
                    continue; // the implicit first role written out: same meaning
                }
                ctx.error(rn, "?actor is the implicit first role of every action and cannot be declared here");
                continue;
            }
            if (!names.add(name)) {
                ctx.error(rn, "duplicate role " + name);
                continue;
            }
            ctx.define(name);
            Expr def = r.value() == null ? null : exprs.value(r.value());
            if (type != null) {
                out.add(new Role(name, type, semType, def));
            }
        }
        return out;
    }

    private void setting(SettingContext s, Map<String, Double> settings) {
        String name = s.ident().getText();
        if (!SETTINGS.contains(name)) {
            ctx.error(s.ident(), "unknown setting '" + name + "'" + didYouMean(name, SETTINGS)
                    + " (the settings are benefit, cost, minurg, maxurg and timeout)");
            return;
        }
        double v;
        try {
            v = Double.parseDouble(ExpressionBuilder.stripSuffix(s.NUMBER().getText()));
        } catch (NumberFormatException e) {
            ctx.error(s.NUMBER().getSymbol(), "malformed number " + s.NUMBER().getText());
            return;
        }
        if (Double.isInfinite(v)) {
            ctx.error(s.NUMBER().getSymbol(), "number " + s.NUMBER().getText() + " is too large");
            return;
        }
        if (name.equals("timeout") && (v < 0 || v != Math.rint(v))) {
            ctx.error(s.NUMBER().getSymbol(), "timeout is a whole number of milliseconds (0 for none)");
            return;
        }
        if (settings.put(name, v) != null) {
            ctx.error(s.ident(), name + " is set twice");
        }
    }

    // ------------------------------------------------------------------ conditions and effects

    private void conditions(ConditionsBlockContext block, List<ConditionClause> out) {
        for (ConditionItemContext item : block.conditionItem()) {
            if (item.condition() != null) {
                ConditionContext c = item.condition();
                ConditionType kind = conditionType(c.conditionKind());
                ConditionAtom atom = new ConditionAtom(exprs.predicate(c.predicate()), observability(c.observeFlag()));
                if (kind != null) {
                    out.add(new ConditionClause(kind, List.of(atom)));
                }
            } else {
                OrBlockContext or = item.orBlock();
                List<ConditionContext> cs = or.condition();
                if (cs.size() < 2) {
                    ctx.error(or, "an or block needs at least two conditions (it has " + cs.size() + ")");
                    continue;
                }
                ConditionType kind = null;
                List<ConditionAtom> atoms = new ArrayList<>();
                for (ConditionContext c : cs) {
                    ConditionType k = conditionType(c.conditionKind());
                    if (kind == null) {
                        kind = k;
                    } else if (k != null && k != kind) {
                        ctx.error(c, "an or block cannot mix " + kind.name().toLowerCase() + " and "
                                + k.name().toLowerCase() + " conditions");
                    }
                    atoms.add(new ConditionAtom(exprs.predicate(c.predicate()), observability(c.observeFlag())));
                }
                if (kind != null) {
                    out.add(new ConditionClause(kind, atoms));
                }
            }
        }
    }

    /** The kind of a condition, or null (reported) when the name is not one. */
    private ConditionType conditionType(ConditionKindContext k) {
        String name = k.getText();
        switch (name) {
            case "pre":
                return ConditionType.PRE;
            case "overall":
                return ConditionType.OVERALL;
            case "obligation":
                return ConditionType.OBLIGATION;
            default:
                ctx.error(k, "unknown condition kind '" + name + "'" + didYouMean(name, CONDITION_KINDS)
                        + " (conditions are pre, overall and obligation; what an action brings about is"
                        + " written in its effects)");
                return null;
        }
    }

    /** The type of an effect, or null (reported) when the name is not one. */
    private EffectType effectType(EffectKindContext k) {
        String name = k.getText();
        switch (name) {
            case "always":
                return EffectType.ALWAYS;
            case "success":
                return EffectType.SUCCESS;
            case "failure":
                return EffectType.FAILURE;
            case "nonperf":
                return EffectType.NONPERF;
            default:
                ctx.error(k, "unknown effect type '" + name + "'" + didYouMean(name, EFFECT_TYPES)
                        + " (the effect types are always, success, failure and nonperf)");
                return null;
        }
    }

    private static Observability observability(ObserveFlagContext f) {
        if (f == null) {
            return Observability.DEFAULT;
        }
        return f.TRUE() != null || f.OBS() != null ? Observability.OBSERVE : Observability.INFER;
    }

    private InterruptHook hook(HookContext h) {
        InterruptHook.Kind kind = h.hookKind().CANCEL() != null ? InterruptHook.Kind.CANCEL
                : h.hookKind().SUSPEND() != null ? InterruptHook.Kind.SUSPEND : InterruptHook.Kind.RESUME;
        if (h.RESET() != null) {
            if (kind != InterruptHook.Kind.RESUME) {
                ctx.error(h.RESET().getSymbol(), "reset is only allowed as the resume hook");
            }
            return new InterruptHook(kind, null, true);
        }
        Expr.Call call = exprs.call(h.call());
        if (call.kind() == CallKind.OP || call.kind() == CallKind.OBS) {
            ctx.error(h.call(), "an onInterrupt hook calls act:, tsc: or goal:, not " + call.kind().keyword() + ":");
        }
        return new InterruptHook(kind, call, false);
    }
}
