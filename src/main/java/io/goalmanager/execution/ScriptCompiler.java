package io.goalmanager.execution;

import io.goalmanager.annotations.ConditionType;
import io.goalmanager.annotations.EffectType;
import io.goalmanager.asl.ast.ActionDefinition;
import io.goalmanager.asl.ast.Block;
import io.goalmanager.asl.ast.CallKind;
import io.goalmanager.asl.ast.ConditionAtom;
import io.goalmanager.asl.ast.ConditionClause;
import io.goalmanager.asl.ast.EffectSpec;
import io.goalmanager.asl.ast.Expr;
import io.goalmanager.asl.ast.InterruptHook;
import io.goalmanager.asl.ast.Pos;
import io.goalmanager.asl.ast.Role;
import io.goalmanager.asl.ast.Stmt;
import io.goalmanager.db.ActionEntry;
import io.goalmanager.db.OperatorDatabase;
import io.goalmanager.db.ScriptEntry;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;
import io.goalmanager.goal.ActionStatus;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * Compiles an action (its definition's tree, or a primitive's signature) once into a
 * {@link CompiledAction}: every variable gets a slot, predicates become templates, calls become
 * call nodes with their operator overloads looked up.
 */
final class ScriptCompiler {
    private final OperatorDatabase ops;
    private final Map<String, Integer> slots = new HashMap<>();
    private final List<Class<?>> types = new ArrayList<>();

    private ScriptCompiler(OperatorDatabase ops) {
        this.ops = ops;
    }

    static CompiledAction compile(ActionEntry entry, OperatorDatabase ops) {
        return new ScriptCompiler(ops).build(entry);
    }

    private int slot(String name, Class<?> type) {
        Integer s = slots.get(name);
        if (s != null) {
            if (types.get(s) == Object.class && type != Object.class) {
                types.set(s, type);
            }
            return s;
        }
        slots.put(name, types.size());
        types.add(type);
        return types.size() - 1;
    }

    private int slot(String name) {
        Integer s = slots.get(name);
        return s != null ? s : slot(name, Object.class);
    }

    private CompiledAction build(ActionEntry e) {
        slot("?actor", Symbol.class);
        int[] inputSlots = new int[e.getInputs().size()];
        for (int i = 0; i < inputSlots.length; i++) {
            Role r = e.getInputs().get(i);
            inputSlots[i] = slot(r.name(), r.type().type());
        }
        int[] returnSlots = new int[e.getReturns().size()];
        for (int i = 0; i < returnSlots.length; i++) {
            Role r = e.getReturns().get(i);
            returnSlots[i] = slot(r.name(), r.type().type());
        }
        ActionDefinition def = e instanceof ScriptEntry ? ((ScriptEntry) e).getDefinition() : null;
        if (def != null) {
            collect(def.body());
        }
        for (ConditionClause c : e.getConditions()) {
            for (ConditionAtom a : c.options()) {
                collect(a.predicate());
            }
        }
        for (EffectSpec x : e.getEffects()) {
            collect(x.predicate());
        }
        for (InterruptHook h : e.getHooks()) {
            if (h.call() != null) {
                collect(h.call());
            }
        }
        // everything has a slot now: compile
        Nodes.Expr[] inputDefaults = new Nodes.Expr[inputSlots.length];
        for (int i = 0; i < inputSlots.length; i++) {
            Expr d = e.getInputs().get(i).defaultValue();
            inputDefaults[i] = d == null ? null : expr(d);
        }
        Nodes.Expr[] returnDefaults = new Nodes.Expr[returnSlots.length];
        for (int i = 0; i < returnSlots.length; i++) {
            Expr d = e.getReturns().get(i).defaultValue();
            returnDefaults[i] = d == null ? null : expr(d);
        }
        Nodes.Stmt body = def == null ? null : block(def.body(), def.pos());
        List<Nodes.Expr> cancel = new ArrayList<>();
        List<Nodes.Expr> suspend = new ArrayList<>();
        List<Nodes.Expr> resume = new ArrayList<>();
        for (InterruptHook h : e.getHooks()) {
            if (h.call() == null) {
                continue;
            }
            Nodes.Expr call = expr(h.call());
            (h.kind() == InterruptHook.Kind.CANCEL ? cancel : h.kind() == InterruptHook.Kind.SUSPEND ? suspend : resume).add(call);
        }
        return new CompiledAction(e, Map.copyOf(slots), types.toArray(new Class<?>[0]), inputSlots, inputDefaults,
                returnSlots, returnDefaults, clauses(e, ConditionType.PRE), clauses(e, ConditionType.OVERALL),
                clauses(e, ConditionType.OBLIGATION), effects(e, EffectType.ALWAYS), effects(e, EffectType.SUCCESS),
                effects(e, EffectType.FAILURE), effects(e, EffectType.NONPERF), body,
                cancel.toArray(new Nodes.Expr[0]), suspend.toArray(new Nodes.Expr[0]), resume.toArray(new Nodes.Expr[0]));
    }

    private CompiledAction.Clause[] clauses(ActionEntry e, ConditionType kind) {
        List<CompiledAction.Clause> out = new ArrayList<>();
        for (ConditionClause c : e.getConditions(kind)) {
            CompiledAction.Atom[] atoms = new CompiledAction.Atom[c.options().size()];
            for (int i = 0; i < atoms.length; i++) {
                ConditionAtom a = c.options().get(i);
                atoms[i] = new CompiledAction.Atom(new Template(a.predicate(), slots), a.observability());
            }
            out.add(new CompiledAction.Clause(kind, atoms));
        }
        return out.toArray(new CompiledAction.Clause[0]);
    }

    private CompiledAction.Effect[] effects(ActionEntry e, EffectType type) {
        List<CompiledAction.Effect> out = new ArrayList<>();
        for (EffectSpec x : e.getEffects(type)) {
            out.add(new CompiledAction.Effect(new Template(x.predicate(), slots), x.observability()));
        }
        return out.toArray(new CompiledAction.Effect[0]);
    }

    // ------------------------------------------------------------------ collecting variables

    private void collect(Term t) {
        for (Variable v : t.getVariables()) {
            String n = v.getName();
            if (n.startsWith("?") || n.startsWith("!")) {
                slot(n);
            }
        }
    }

    private void collect(Block b) {
        for (Stmt s : b.statements()) {
            collect(s);
        }
    }

    private void collect(Stmt s) {
        if (s instanceof Stmt.Eval) {
            collect(((Stmt.Eval) s).expr());
        } else if (s instanceof Stmt.Assign) {
            Stmt.Assign a = (Stmt.Assign) s;
            for (String t : a.targets()) {
                slot(t);
            }
            collect(a.value());
        } else if (s instanceof Stmt.Declare) {
            Stmt.Declare d = (Stmt.Declare) s;
            slot(d.name(), d.type().type());
            if (d.init() != null) {
                collect(d.init());
            }
        } else if (s instanceof Stmt.If) {
            Stmt.If i = (Stmt.If) s;
            for (Stmt.Branch b : i.branches()) {
                collect(b.condition());
                collect(b.body());
            }
            collect(i.otherwise());
        } else if (s instanceof Stmt.While) {
            collect(((Stmt.While) s).condition());
            collect(((Stmt.While) s).body());
        } else if (s instanceof Stmt.For) {
            Stmt.For f = (Stmt.For) s;
            slot(f.variable());
            if (f.init() != null) {
                collect(f.init());
            }
            collect(f.bound());
            if (f.step() != null) {
                collect(f.step());
            }
            collect(f.body());
        } else if (s instanceof Stmt.Foreach) {
            Stmt.Foreach f = (Stmt.Foreach) s;
            slot(f.variable());
            collect(f.collection());
            collect(f.body());
        } else if (s instanceof Stmt.Try) {
            Stmt.Try t = (Stmt.Try) s;
            collect(t.body());
            for (Stmt.Catch c : t.catches()) {
                if (c.variable() != null) {
                    slot(c.variable());
                }
                collect(c.body());
            }
            if (t.finallyBlock() != null) {
                collect(t.finallyBlock());
            }
        } else if (s instanceof Stmt.Exit) {
            Stmt.Exit x = (Stmt.Exit) s;
            if (x.status() != null) {
                collect(x.status());
            }
            if (x.condition() != null) {
                collect(x.condition());
            }
        }
    }

    private void collect(Expr e) {
        if (e instanceof Expr.Var) {
            slot(((Expr.Var) e).name());
        } else if (e instanceof Expr.TermValue) {
            collect(((Expr.TermValue) e).term());
        } else if (e instanceof Expr.Call) {
            Expr.Call c = (Expr.Call) e;
            if (isVariableName(c.name())) {
                slot(c.name());
            }
            if (c.actor() != null) {
                collect(c.actor());
            }
            for (Expr a : c.args()) {
                collect(a);
            }
        } else if (e instanceof Expr.Async) {
            collect(((Expr.Async) e).body());
        } else if (e instanceof Expr.Join) {
            collect(((Expr.Join) e).id());
            if (((Expr.Join) e).timeout() != null) {
                collect(((Expr.Join) e).timeout());
            }
        } else if (e instanceof Expr.Not) {
            collect(((Expr.Not) e).operand());
        } else if (e instanceof Expr.And) {
            ((Expr.And) e).operands().forEach(this::collect);
        } else if (e instanceof Expr.Or) {
            ((Expr.Or) e).operands().forEach(this::collect);
        }
    }

    // ------------------------------------------------------------------ statements

    private Nodes.Stmt block(Block b, Pos pos) {
        Nodes.Stmt[] out = new Nodes.Stmt[b.statements().size()];
        for (int i = 0; i < out.length; i++) {
            out[i] = stmt(b.statements().get(i));
        }
        return new Nodes.Block(out, pos);
    }

    private Nodes.Stmt stmt(Stmt s) {
        Pos p = s.pos();
        if (s instanceof Stmt.Eval) {
            return new Nodes.Eval(expr(((Stmt.Eval) s).expr()), p);
        }
        if (s instanceof Stmt.Assign) {
            Stmt.Assign a = (Stmt.Assign) s;
            if (a.targets().size() == 1) {
                return new Nodes.Assign(slots.get(a.targets().get(0)), expr(a.value()), p);
            }
            int[] ts = new int[a.targets().size()];
            for (int i = 0; i < ts.length; i++) {
                ts[i] = slots.get(a.targets().get(i));
            }
            return new Nodes.AssignMany(ts, expr(a.value()), p);
        }
        if (s instanceof Stmt.Declare) {
            Stmt.Declare d = (Stmt.Declare) s;
            return d.init() == null ? new Nodes.Nop(p) : new Nodes.Assign(slots.get(d.name()), expr(d.init()), p);
        }
        if (s instanceof Stmt.If) {
            Stmt.If i = (Stmt.If) s;
            Nodes.Expr[] conds = new Nodes.Expr[i.branches().size()];
            Nodes.Stmt[] bodies = new Nodes.Stmt[conds.length];
            for (int k = 0; k < conds.length; k++) {
                conds[k] = expr(i.branches().get(k).condition());
                bodies[k] = block(i.branches().get(k).body(), p);
            }
            Nodes.Stmt otherwise = i.otherwise().isEmpty() ? null : block(i.otherwise(), p);
            return new Nodes.If(conds, bodies, otherwise, p);
        }
        if (s instanceof Stmt.While) {
            Stmt.While w = (Stmt.While) s;
            return new Nodes.While(expr(w.condition()), block(w.body(), p), w.doWhile(), p);
        }
        if (s instanceof Stmt.For) {
            Stmt.For f = (Stmt.For) s;
            return new Nodes.For(slots.get(f.variable()), f.init() == null ? null : expr(f.init()), f.comparison(),
                    expr(f.bound()), f.update(), f.step() == null ? null : expr(f.step()), block(f.body(), p), p);
        }
        if (s instanceof Stmt.Foreach) {
            Stmt.Foreach f = (Stmt.Foreach) s;
            return new Nodes.Foreach(slots.get(f.variable()), expr(f.collection()), block(f.body(), p), p);
        }
        if (s instanceof Stmt.Try) {
            Stmt.Try t = (Stmt.Try) s;
            Nodes.Catch[] cs = new Nodes.Catch[t.catches().size()];
            for (int i = 0; i < cs.length; i++) {
                Stmt.Catch c = t.catches().get(i);
                cs[i] = new Nodes.Catch(c.status() == null ? null : ActionStatus.byName(c.status()),
                        c.variable() == null ? -1 : slots.get(c.variable()), block(c.body(), c.pos()));
            }
            return new Nodes.Try(block(t.body(), p), cs, t.finallyBlock() == null ? null : block(t.finallyBlock(), p), p);
        }
        if (s instanceof Stmt.Exit) {
            Stmt.Exit x = (Stmt.Exit) s;
            Nodes.Expr status = null;
            if (x.status() instanceof Expr.Literal && ((Expr.Literal) x.status()).value() instanceof Symbol) {
                String name = ((Symbol) ((Expr.Literal) x.status()).value()).getName();
                ActionStatus st = ActionStatus.byName(name);
                status = new Nodes.Const(st != null ? st : name);
            } else if (x.status() != null) {
                status = expr(x.status());
            }
            return new Nodes.Exit(status, x.condition() == null ? null : expr(x.condition()), p);
        }
        return new Nodes.Return(p);
    }

    // ------------------------------------------------------------------ expressions

    private Nodes.Expr[] exprs(List<Expr> list) {
        Nodes.Expr[] out = new Nodes.Expr[list.size()];
        for (int i = 0; i < out.length; i++) {
            out[i] = expr(list.get(i));
        }
        return out;
    }

    private Nodes.Expr expr(Expr e) {
        if (e instanceof Expr.Literal) {
            return new Nodes.Const(((Expr.Literal) e).value());
        }
        if (e instanceof Expr.Text) {
            return text(((Expr.Text) e).raw());
        }
        if (e instanceof Expr.Var) {
            return new Nodes.Var(slots.get(((Expr.Var) e).name()));
        }
        if (e instanceof Expr.TermValue) {
            return new Nodes.TermValue(new Template(Predicate.of(((Expr.TermValue) e).term()), slots));
        }
        if (e instanceof Expr.Call) {
            return call((Expr.Call) e);
        }
        if (e instanceof Expr.Async) {
            return new Nodes.Async(block(((Expr.Async) e).body(), ((Expr.Async) e).pos()));
        }
        if (e instanceof Expr.Join) {
            Expr.Join j = (Expr.Join) e;
            return new Nodes.Join(expr(j.id()), j.timeout() == null ? null : expr(j.timeout()));
        }
        if (e instanceof Expr.Not) {
            return new Nodes.Not(expr(((Expr.Not) e).operand()));
        }
        if (e instanceof Expr.And) {
            return new Nodes.And(exprs(((Expr.And) e).operands()));
        }
        return new Nodes.Or(exprs(((Expr.Or) e).operands()));
    }

    private Nodes.Expr call(Expr.Call c) {
        Nodes.Expr actor = c.actor() == null ? null : expr(c.actor());
        Nodes.Expr[] args = exprs(c.args());
        switch (c.kind()) {
            case OP:
                return new Nodes.OpCall(c.name(), args, ops.get(c.name()));
            case ACT:
                return new Nodes.ActCall(c.name(), actor, args, c.pos());
            case TSC:
                return new Nodes.TscCall(c.name(), actor, args);
            default:
                String[] varNames = new String[args.length];
                Symbol[] syms = new Symbol[args.length];
                for (int i = 0; i < args.length; i++) {
                    Expr a = c.args().get(i);
                    if (a instanceof Expr.Var) {
                        varNames[i] = ((Expr.Var) a).name();
                        syms[i] = new Variable(varNames[i]);
                    } else {
                        syms[i] = new Symbol("_");
                    }
                }
                int nameSlot = isVariableName(c.name()) ? slots.get(c.name()) : -1;
                if (c.kind() == CallKind.GOAL) {
                    return new Nodes.GoalCall(c.name(), nameSlot, actor, args, varNames);
                }
                String functor = nameSlot >= 0 ? "_" : c.name();
                return new Nodes.ObsCall(c.name(), nameSlot, actor, args, varNames, new Template(new Predicate(functor, syms), slots));
        }
    }

    /** Splits a string literal into text and the variables to interpolate ({@code \?x} stays literal). */
    private Nodes.Expr text(String raw) {
        List<String> literals = new ArrayList<>();
        List<Integer> vars = new ArrayList<>();
        List<String> names = new ArrayList<>();
        StringBuilder sb = new StringBuilder();
        int n = raw.length();
        for (int i = 0; i < n; i++) {
            char c = raw.charAt(i);
            if (c == '\\' && i + 1 < n) {
                char x = raw.charAt(++i);
                sb.append(x == 'n' ? '\n' : x == 't' ? '\t' : x == 'r' ? '\r' : x);
                continue;
            }
            if ((c == '?' || c == '!') && i + 1 < n && isNameStart(raw.charAt(i + 1))) {
                int j = i + 1;
                while (j < n && isNamePart(raw.charAt(j))) {
                    j++;
                }
                String name = raw.substring(i, j);
                Integer slot = slots.get(name);
                if (slot != null) {
                    literals.add(sb.toString());
                    sb.setLength(0);
                    vars.add(slot);
                    names.add(name);
                    i = j - 1;
                    continue;
                }
            }
            sb.append(c);
        }
        literals.add(sb.toString());
        int[] vs = new int[vars.size()];
        for (int i = 0; i < vs.length; i++) {
            vs[i] = vars.get(i);
        }
        return new Nodes.Text(literals.toArray(new String[0]), vs, names.toArray(new String[0]));
    }

    private static boolean isVariableName(String name) {
        return name.startsWith("?") || name.startsWith("!");
    }

    private static boolean isNameStart(char c) {
        return Character.isLetter(c) || c == '_' || c == '$';
    }

    private static boolean isNamePart(char c) {
        return Character.isLetterOrDigit(c) || c == '_' || c == '$';
    }
}
