package io.goalmanager.execution;

import io.goalmanager.annotations.ConditionType;
import io.goalmanager.annotations.EffectType;
import io.goalmanager.asl.ast.ActionDefinition;
import io.goalmanager.asl.ast.ConditionAtom;
import io.goalmanager.asl.ast.ConditionClause;
import io.goalmanager.asl.ast.EffectSpec;
import io.goalmanager.asl.ast.Expr;
import io.goalmanager.asl.ast.InterruptHook;
import io.goalmanager.asl.ast.Role;
import io.goalmanager.db.ActionEntry;
import io.goalmanager.db.OperatorDatabase;
import io.goalmanager.db.ScriptEntry;
import io.goalmanager.fol.Symbol;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;

/**
 * Compiles an action (its definition's tree, or a primitive's signature) once into a
 * {@link CompiledAction}: first every variable gets a slot ({@link SlotCollector}), then the
 * statements and expressions become nodes ({@link StatementCompiler}, {@link ExpressionCompiler})
 * and conditions and effects templates.
 */
final class ScriptCompiler {
    private final SlotTable slots = new SlotTable();
    private final StatementCompiler statements;
    private final ExpressionCompiler exprs;

    private ScriptCompiler(OperatorDatabase ops) {
        this.statements = new StatementCompiler(slots, ops);
        this.exprs = statements.expressions();
    }

    static CompiledAction compile(ActionEntry entry, OperatorDatabase ops) {
        return new ScriptCompiler(ops).build(entry);
    }

    private CompiledAction build(ActionEntry e) {
        slots.slot("?actor", Symbol.class);
        int[] inputSlots = new int[e.getInputs().size()];
        for (int i = 0; i < inputSlots.length; i++) {
            Role r = e.getInputs().get(i);
            inputSlots[i] = slots.slot(r.name(), r.type().type());
        }
        int[] returnSlots = new int[e.getReturns().size()];
        for (int i = 0; i < returnSlots.length; i++) {
            Role r = e.getReturns().get(i);
            returnSlots[i] = slots.slot(r.name(), r.type().type());
        }
        ActionDefinition def = e instanceof ScriptEntry ? ((ScriptEntry) e).getDefinition() : null;
        SlotCollector collector = new SlotCollector(slots);
        if (def != null) {
            collector.walk(def.body());
        }
        for (ConditionClause c : e.getConditions()) {
            for (ConditionAtom a : c.options()) {
                collector.term(a.predicate());
            }
        }
        for (EffectSpec x : e.getEffects()) {
            collector.term(x.predicate());
        }
        for (InterruptHook h : e.getHooks()) {
            collector.walk(h.call());
        }
        // everything has a slot now: compile
        ExprNode[] inputDefaults = new ExprNode[inputSlots.length];
        for (int i = 0; i < inputSlots.length; i++) {
            Expr d = e.getInputs().get(i).defaultValue();
            inputDefaults[i] = d == null ? null : exprs.compile(d);
        }
        ExprNode[] returnDefaults = new ExprNode[returnSlots.length];
        for (int i = 0; i < returnSlots.length; i++) {
            Expr d = e.getReturns().get(i).defaultValue();
            returnDefaults[i] = d == null ? null : exprs.compile(d);
        }
        StmtNode body = def == null ? null : statements.block(def.body(), def.pos());
        List<ExprNode> cancel = new ArrayList<>();
        List<ExprNode> suspend = new ArrayList<>();
        List<ExprNode> resume = new ArrayList<>();
        for (InterruptHook h : e.getHooks()) {
            if (h.call() == null) {
                continue;
            }
            ExprNode call = exprs.compile(h.call());
            (h.kind() == InterruptHook.Kind.CANCEL ? cancel : h.kind() == InterruptHook.Kind.SUSPEND ? suspend : resume).add(call);
        }
        return new CompiledAction(e, Map.copyOf(slots.index()), slots.types(), inputSlots, inputDefaults,
                returnSlots, returnDefaults, clauses(e, ConditionType.PRE), clauses(e, ConditionType.OVERALL),
                clauses(e, ConditionType.OBLIGATION), effects(e, EffectType.ALWAYS), effects(e, EffectType.SUCCESS),
                effects(e, EffectType.FAILURE), effects(e, EffectType.NONPERF), body,
                cancel.toArray(new ExprNode[0]), suspend.toArray(new ExprNode[0]), resume.toArray(new ExprNode[0]));
    }

    private CompiledAction.Clause[] clauses(ActionEntry e, ConditionType kind) {
        List<CompiledAction.Clause> out = new ArrayList<>();
        for (ConditionClause c : e.getConditions(kind)) {
            CompiledAction.Atom[] atoms = new CompiledAction.Atom[c.options().size()];
            for (int i = 0; i < atoms.length; i++) {
                ConditionAtom a = c.options().get(i);
                atoms[i] = new CompiledAction.Atom(new Template(a.predicate(), slots.index()), a.observability());
            }
            out.add(new CompiledAction.Clause(kind, atoms));
        }
        return out.toArray(new CompiledAction.Clause[0]);
    }

    private CompiledAction.Effect[] effects(ActionEntry e, EffectType type) {
        List<CompiledAction.Effect> out = new ArrayList<>();
        for (EffectSpec x : e.getEffects(type)) {
            out.add(new CompiledAction.Effect(new Template(x.predicate(), slots.index()), x.observability()));
        }
        return out.toArray(new CompiledAction.Effect[0]);
    }
}
