package io.goalmanager.execution;

import io.goalmanager.asl.ast.Pos;
import io.goalmanager.db.ActionEntry;
import io.goalmanager.db.Operator;
import io.goalmanager.db.PrimitiveEntry;
import io.goalmanager.fol.Justification;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;
import io.goalmanager.goal.ActionStatus;
import io.goalmanager.operators.Comparisons;
import io.goalmanager.operators.Overloads;

import java.lang.reflect.Array;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;
import java.util.Map;

/**
 * The executable tree a script compiles to: one node kind per construct. Variables are slot
 * indexes resolved at compile time; predicates are templates; operator overloads are cached at
 * each call site. Nothing here parses text.
 */
final class Nodes {
    private Nodes() {
    }

    // ================================================================== base classes

    /** A statement. */
    abstract static class Stmt {
        final Pos pos;

        Stmt(Pos pos) {
            this.pos = pos;
        }

        abstract void exec(ActionContext ctx);
    }

    /** An expression; {@link #test} gives its truth (a failure is false). */
    abstract static class Expr {
        abstract Object eval(ActionContext ctx);

        boolean test(ActionContext ctx) {
            try {
                return Values.truth(eval(ctx));
            } catch (ActionFailure f) {
                return false;
            }
        }
    }

    /** Several return values of one call, copied to the variables on the left of {@code =}. */
    static final class MultiValue {
        final Object[] values;

        MultiValue(Object[] values) {
            this.values = values;
        }

        Object first() {
            return values.length == 0 ? null : values[0];
        }
    }

    static Object single(Object v) {
        return v instanceof MultiValue ? ((MultiValue) v).first() : v;
    }

    static void store(ActionContext ctx, int slot, Object v) {
        Class<?> t = ctx.code.slotTypes[slot];
        try {
            ctx.slots[slot] = Values.convert(v, t);
        } catch (ClassCastException e) {
            throw new ActionFailure(ActionStatus.FAIL, new Predicate("badValue",
                    new Symbol(nameOf(ctx, slot)), new Symbol(String.valueOf(e.getMessage()))));
        }
    }

    static String nameOf(ActionContext ctx, int slot) {
        for (Map.Entry<String, Integer> e : ctx.code.slotIndex.entrySet()) {
            if (e.getValue() == slot) {
                return e.getKey();
            }
        }
        return "#" + slot;
    }

    // ================================================================== statements

    /** A sequence of statements, each preceded by the checkpoint (cancel, suspend, timeout, overall). */
    static final class Block extends Stmt {
        final Stmt[] stmts;

        Block(Stmt[] stmts, Pos pos) {
            super(pos);
            this.stmts = stmts;
        }

        @Override
        void exec(ActionContext ctx) {
            for (Stmt s : stmts) {
                ctx.checkpoint();
                try {
                    s.exec(ctx);
                } catch (ActionFailure | ExitSignal | CancelSignal e) {
                    throw e;
                } catch (RuntimeException e) {
                    throw ActionFailure.exception(e); // a bug or bad value in one step fails the step, not the goal manager
                }
            }
        }
    }

    /** A call whose value is dropped. */
    static final class Eval extends Stmt {
        final Expr expr;

        Eval(Expr expr, Pos pos) {
            super(pos);
            this.expr = expr;
        }

        @Override
        void exec(ActionContext ctx) {
            expr.eval(ctx);
        }
    }

    /** {@code !x = value;} converted to the variable's declared type. */
    static final class Assign extends Stmt {
        final int slot;
        final Expr value;

        Assign(int slot, Expr value, Pos pos) {
            super(pos);
            this.slot = slot;
            this.value = value;
        }

        @Override
        void exec(ActionContext ctx) {
            store(ctx, slot, single(value.eval(ctx)));
        }
    }

    /** {@code (!a, !b) = act:f();}: the return values in order. */
    static final class AssignMany extends Stmt {
        final int[] slots;
        final Expr value;

        AssignMany(int[] slots, Expr value, Pos pos) {
            super(pos);
            this.slots = slots;
            this.value = value;
        }

        @Override
        void exec(ActionContext ctx) {
            Object v = value.eval(ctx);
            Object[] values = v instanceof MultiValue ? ((MultiValue) v).values : new Object[] {v};
            for (int i = 0; i < slots.length; i++) {
                store(ctx, slots[i], i < values.length ? values[i] : null);
            }
        }
    }

    /** if / elseif / else. */
    static final class If extends Stmt {
        final Expr[] conditions;
        final Stmt[] bodies;
        final Stmt otherwise;

        If(Expr[] conditions, Stmt[] bodies, Stmt otherwise, Pos pos) {
            super(pos);
            this.conditions = conditions;
            this.bodies = bodies;
            this.otherwise = otherwise;
        }

        @Override
        void exec(ActionContext ctx) {
            for (int i = 0; i < conditions.length; i++) {
                if (conditions[i].test(ctx)) {
                    bodies[i].exec(ctx);
                    return;
                }
            }
            if (otherwise != null) {
                otherwise.exec(ctx);
            }
        }
    }

    /** while (c) {..} and do {..} while (c). */
    static final class While extends Stmt {
        final Expr condition;
        final Stmt body;
        final boolean doWhile;

        While(Expr condition, Stmt body, boolean doWhile, Pos pos) {
            super(pos);
            this.condition = condition;
            this.body = body;
            this.doWhile = doWhile;
        }

        @Override
        void exec(ActionContext ctx) {
            if (doWhile) {
                do {
                    body.exec(ctx);
                    ctx.checkpoint();
                } while (condition.test(ctx));
                return;
            }
            while (condition.test(ctx)) {
                body.exec(ctx);
                ctx.checkpoint();
            }
        }
    }

    /** for (!i = init; !i cmp bound; update): the loop variable is an int. */
    static final class For extends Stmt {
        final int slot;
        final Expr init;
        final String comparison;
        final Expr bound;
        final String update;
        final Expr step;
        final Stmt body;

        For(int slot, Expr init, String comparison, Expr bound, String update, Expr step, Stmt body, Pos pos) {
            super(pos);
            this.slot = slot;
            this.init = init;
            this.comparison = comparison;
            this.bound = bound;
            this.update = update;
            this.step = step;
            this.body = body;
        }

        @Override
        void exec(ActionContext ctx) {
            Object[] s = ctx.slots;
            if (init != null) {
                s[slot] = asInt(single(init.eval(ctx)));
            }
            while (true) {
                ctx.checkpoint();
                if (!compare(s[slot], single(bound.eval(ctx)))) {
                    return;
                }
                body.exec(ctx);
                int i = asInt(s[slot]);
                switch (update) {
                    case "++":
                        s[slot] = i + 1;
                        break;
                    case "--":
                        s[slot] = i - 1;
                        break;
                    case "+=":
                        s[slot] = i + asInt(single(step.eval(ctx)));
                        break;
                    case "-=":
                        s[slot] = i - asInt(single(step.eval(ctx)));
                        break;
                    case "*=":
                        s[slot] = i * asInt(single(step.eval(ctx)));
                        break;
                    case "/=": {
                        int d = asInt(single(step.eval(ctx)));
                        if (d == 0) {
                            throw ActionFailure.fail("divisionByZero", new Symbol(nameOf(ctx, slot)));
                        }
                        s[slot] = i / d;
                        break;
                    }
                    default:
                        s[slot] = asInt(single(step.eval(ctx)));
                }
            }
        }

        private boolean compare(Object a, Object b) {
            switch (comparison) {
                case "==":
                    return Comparisons.same(a, b);
                case "!=":
                    return !Comparisons.same(a, b);
                default:
                    int c = Comparisons.compare(a, b);
                    switch (comparison) {
                        case "lt":
                            return c < 0;
                        case "le":
                            return c <= 0;
                        case "gt":
                            return c > 0;
                        default:
                            return c >= 0;
                    }
            }
        }

        private static int asInt(Object v) {
            if (v instanceof Integer) {
                return (Integer) v;
            }
            try {
                return (Integer) Values.convert(v, int.class);
            } catch (ClassCastException e) {
                throw ActionFailure.fail("notANumber", Values.toSymbol(v));
            }
        }
    }

    /** foreach (!x : collection): lists, sets, maps (their entries), arrays. */
    static final class Foreach extends Stmt {
        final int slot;
        final Expr collection;
        final Stmt body;

        Foreach(int slot, Expr collection, Stmt body, Pos pos) {
            super(pos);
            this.slot = slot;
            this.collection = collection;
            this.body = body;
        }

        @Override
        void exec(ActionContext ctx) {
            Object c = single(collection.eval(ctx));
            Iterator<?> it;
            if (c instanceof Iterable) {
                // a snapshot: the body may change the collection
                List<Object> copy = new ArrayList<>();
                for (Object o : (Iterable<?>) c) {
                    copy.add(o);
                }
                it = copy.iterator();
            } else if (c instanceof Map) {
                it = new ArrayList<Object>(((Map<?, ?>) c).entrySet()).iterator();
            } else if (c != null && c.getClass().isArray()) {
                List<Object> copy = new ArrayList<>();
                for (int i = 0; i < Array.getLength(c); i++) {
                    copy.add(Array.get(c, i));
                }
                it = copy.iterator();
            } else if (c instanceof Term) {
                it = ((Term) c).getArgs().iterator();
            } else {
                throw ActionFailure.fail("notACollection", Values.toSymbol(c));
            }
            while (it.hasNext()) {
                ctx.checkpoint();
                store(ctx, slot, it.next());
                body.exec(ctx);
            }
        }
    }

    /** One catch clause: a status (null: any failure), the variable for the fail condition (-1: none). */
    static final class Catch {
        final ActionStatus status;
        final int slot;
        final Stmt body;

        Catch(ActionStatus status, int slot, Stmt body) {
            this.status = status;
            this.slot = slot;
            this.body = body;
        }
    }

    /** try / catch / finally (SPEC.md section 3). */
    static final class Try extends Stmt {
        final Stmt body;
        final Catch[] catches;
        final Stmt finallyBlock;

        Try(Stmt body, Catch[] catches, Stmt finallyBlock, Pos pos) {
            super(pos);
            this.body = body;
            this.catches = catches;
            this.finallyBlock = finallyBlock;
        }

        @Override
        void exec(ActionContext ctx) {
            RuntimeException pending = null;
            try {
                body.exec(ctx);
            } catch (ActionFailure f) {
                Catch c = match(f.getStatus());
                if (c == null) {
                    pending = f;
                } else {
                    if (c.slot >= 0) {
                        // the fail condition; a variable declared Justification gets it as one (DIARC)
                        ctx.slots[c.slot] = ctx.code.slotTypes[c.slot] == Justification.class
                                ? Justification.ofFailure(f.getCondition()) : f.getCondition();
                    }
                    try {
                        c.body.exec(ctx);
                    } catch (RuntimeException again) {
                        pending = again;
                    }
                }
            } catch (CancelSignal cancel) {
                pending = cancel;
                Catch c = match(ActionStatus.CANCEL);
                if (c != null) {
                    // catch(CANCEL) cleans up; the cancel still completes afterwards
                    ctx.shield++;
                    try {
                        c.body.exec(ctx);
                    } catch (RuntimeException ignored) {
                        // the goal is being cancelled anyway
                    } finally {
                        ctx.shield--;
                    }
                }
            } catch (RuntimeException other) {
                pending = other; // exit, return
            }
            if (finallyBlock != null) {
                ctx.shield++;
                try {
                    finallyBlock.exec(ctx);
                } catch (RuntimeException f) {
                    if (!(pending instanceof CancelSignal)) {
                        pending = f; // a failure in finally replaces the earlier outcome
                    }
                } finally {
                    ctx.shield--;
                }
            }
            if (pending != null) {
                throw pending;
            }
        }

        private Catch match(ActionStatus s) {
            for (Catch c : catches) {
                if (c.status == null ? s != ActionStatus.CANCEL : c.status == s) {
                    return c;
                }
            }
            return null;
        }
    }

    /** exit(STATUS, condition). */
    static final class Exit extends Stmt {
        final Expr status;
        final Expr condition;

        Exit(Expr status, Expr condition, Pos pos) {
            super(pos);
            this.status = status;
            this.condition = condition;
        }

        @Override
        void exec(ActionContext ctx) {
            ActionStatus s = ActionStatus.FAIL;
            if (status != null) {
                Object v = single(status.eval(ctx));
                s = v instanceof ActionStatus ? (ActionStatus) v : ActionStatus.byName(Values.print(v));
                if (s == null) {
                    throw ActionFailure.fail("unknownStatus", Values.toSymbol(v));
                }
            }
            Term cond = null;
            if (condition != null) {
                Object c = single(condition.eval(ctx));
                if (c instanceof Justification) {
                    cond = ((Justification) c).toFailCondition(); // DIARC scripts exit with one
                } else if (c != null) {
                    Symbol sym = Values.toSymbol(c);
                    cond = sym instanceof Term ? (Term) sym : new Predicate(sym.getName());
                }
            }
            if (s != ActionStatus.SUCCESS) {
                // a failing exit is a failure raised here: an enclosing try of the same script can catch it
                throw new ActionFailure(s, cond);
            }
            throw new ExitSignal(s, cond);
        }
    }

    /** return. */
    static final class Return extends Stmt {
        Return(Pos pos) {
            super(pos);
        }

        @Override
        void exec(ActionContext ctx) {
            throw new ExitSignal(ActionStatus.SUCCESS, null);
        }
    }

    /** A statement that does nothing (a declaration without initial value). */
    static final class Nop extends Stmt {
        Nop(Pos pos) {
            super(pos);
        }

        @Override
        void exec(ActionContext ctx) {
            // nothing to do
        }
    }

    // ================================================================== values

    static final class Const extends Expr {
        final Object value;

        Const(Object value) {
            this.value = value;
        }

        @Override
        Object eval(ActionContext ctx) {
            return value;
        }

        @Override
        boolean test(ActionContext ctx) {
            return Values.truth(value);
        }
    }

    static final class Var extends Expr {
        final int slot;

        Var(int slot) {
            this.slot = slot;
        }

        @Override
        Object eval(ActionContext ctx) {
            return ctx.slots[slot];
        }
    }

    /** A string with {@code ?x}/{@code !x} replaced by the values of bound variables. */
    static final class Text extends Expr {
        final String[] literals;
        final int[] slots;
        final String[] names;

        /** literal0 var0 literal1 var1 ... literalN: {@code slots.length == literals.length - 1}. */
        Text(String[] literals, int[] slots, String[] names) {
            this.literals = literals;
            this.slots = slots;
            this.names = names;
        }

        @Override
        Object eval(ActionContext ctx) {
            if (slots.length == 0) {
                return literals[0];
            }
            StringBuilder sb = new StringBuilder(literals[0]);
            for (int i = 0; i < slots.length; i++) {
                Object v = ctx.slots[slots[i]];
                sb.append(v == null ? names[i] : Values.print(v)).append(literals[i + 1]);
            }
            return sb.toString();
        }
    }

    /** A predicate value: bound variables substituted, unbound ones left free. */
    static final class TermValue extends Expr {
        final Template template;

        TermValue(Template template) {
            this.template = template;
        }

        @Override
        Object eval(ActionContext ctx) {
            return template.bind(ctx.slots);
        }
    }

    static final class Not extends Expr {
        final Expr operand;

        Not(Expr operand) {
            this.operand = operand;
        }

        @Override
        Object eval(ActionContext ctx) {
            return !operand.test(ctx);
        }
    }

    static final class And extends Expr {
        final Expr[] operands;

        And(Expr[] operands) {
            this.operands = operands;
        }

        @Override
        Object eval(ActionContext ctx) {
            for (Expr e : operands) {
                if (!e.test(ctx)) {
                    return false;
                }
            }
            return true;
        }
    }

    static final class Or extends Expr {
        final Expr[] operands;

        Or(Expr[] operands) {
            this.operands = operands;
        }

        @Override
        Object eval(ActionContext ctx) {
            for (Expr e : operands) {
                if (e.test(ctx)) {
                    return true;
                }
            }
            return false;
        }
    }

    // ================================================================== calls

    static Object[] evalArgs(Expr[] args, ActionContext ctx) {
        Object[] out = new Object[args.length];
        for (int i = 0; i < args.length; i++) {
            out[i] = single(args[i].eval(ctx));
        }
        return out;
    }

    static Symbol actorOf(Expr actor, ActionContext ctx) {
        if (actor == null) {
            return ctx.actor;
        }
        Object v = single(actor.eval(ctx));
        if (v == null) {
            throw ActionFailure.fail("unboundActor");
        }
        return Values.toSymbol(v);
    }

    /** {@code op:name(args)}: overload chosen by the runtime classes of the arguments, cached here. */
    static final class OpCall extends Expr {
        final String name;
        final Expr[] args;
        final List<Operator> overloads;
        private Class<?>[] cachedClasses;
        private Operator cached;

        OpCall(String name, Expr[] args, List<Operator> overloads) {
            this.name = name;
            this.args = args;
            this.overloads = overloads;
        }

        @Override
        Object eval(ActionContext ctx) {
            Object[] a = evalArgs(args, ctx);
            Operator op = resolve(a);
            if (op == null) {
                Object[] plain = plainValues(a);
                op = plain == null ? null
                        : Overloads.select(overloads, Operator::getParameterTypes, Operator::isVarargs, plain);
                if (op == null) {
                    if (overloads.isEmpty()) {
                        throw ActionFailure.notFound("op:" + name);
                    }
                    throw new ActionFailure(ActionStatus.FAIL, new Predicate("noOverload",
                            new Symbol("op:" + name), new Symbol(describe(a))));
                }
                a = plain;
            }
            try {
                Object r = op.getFunction().apply(ctx, Overloads.arrange(op.getParameterTypes(), op.isVarargs(), a));
                return op.returnsValue() ? r : null;
            } catch (ActionFailure | CancelSignal | ExitSignal e) {
                throw e;
            } catch (Exception e) {
                throw ActionFailure.exception(e);
            }
        }

        private Operator resolve(Object[] a) {
            Class<?>[] k = cachedClasses;
            if (k != null && k.length == a.length) {
                boolean same = true;
                for (int i = 0; i < a.length; i++) {
                    if (a[i] == null || a[i].getClass() != k[i]) {
                        same = false;
                        break;
                    }
                }
                if (same) {
                    return cached;
                }
            }
            Operator op = Overloads.select(overloads, Operator::getParameterTypes, Operator::isVarargs, a);
            if (op != null) {
                Class<?>[] classes = new Class<?>[a.length];
                boolean cacheable = true;
                for (int i = 0; i < a.length; i++) {
                    if (a[i] == null) {
                        cacheable = false;
                        break;
                    }
                    classes[i] = a[i].getClass();
                }
                if (cacheable) {
                    cached = op;
                    cachedClasses = classes;
                }
            }
            return op;
        }

        /** Symbols as the Java values they name (numbers, strings), to retry overload resolution. */
        private static Object[] plainValues(Object[] a) {
            Object[] out = a.clone();
            boolean changed = false;
            for (int i = 0; i < a.length; i++) {
                if (a[i] instanceof Symbol && !(a[i] instanceof Term) && !(a[i] instanceof Variable)) {
                    Symbol s = (Symbol) a[i];
                    out[i] = s.isNumber() ? number(s.getName()) : Values.print(s);
                    changed = true;
                } else if (a[i] instanceof String && isNumeric((String) a[i])) {
                    out[i] = number((String) a[i]);
                    changed = true;
                }
            }
            return changed ? out : null;
        }

        private static boolean isNumeric(String s) {
            return new Symbol(s).isNumber();
        }

        private static Object number(String s) {
            try {
                return Integer.parseInt(s);
            } catch (NumberFormatException e) {
                try {
                    return Long.parseLong(s);
                } catch (NumberFormatException e2) {
                    return Double.parseDouble(s);
                }
            }
        }

        private static String describe(Object[] a) {
            StringBuilder sb = new StringBuilder();
            for (int i = 0; i < a.length; i++) {
                if (i > 0) {
                    sb.append(',');
                }
                sb.append(a[i] == null ? "null" : a[i].getClass().getSimpleName());
            }
            return sb.toString();
        }
    }

    /** {@code [actor.]act:name(args)}: resolved by name and number of arguments, agent-specific first. */
    static final class ActCall extends Expr {
        final String name;
        final Expr actor;
        final Expr[] args;
        final Pos pos;
        private volatile CachedLookup cached;

        ActCall(String name, Expr actor, Expr[] args, Pos pos) {
            this.name = name;
            this.actor = actor;
            this.args = args;
            this.pos = pos;
        }

        @Override
        Object eval(ActionContext ctx) {
            Object[] a = evalArgs(args, ctx);
            Symbol who = actorOf(actor, ctx);
            ActionEntry e = lookup(ctx, who, a.length);
            if (e == null) {
                throw ActionFailure.notFound(name);
            }
            return ctx.interp.invoke(ctx, e, a, who);
        }

        private ActionEntry lookup(ActionContext ctx, Symbol who, int arity) {
            long v = ctx.interp.env.db.getVersion();
            CachedLookup c = cached;
            if (c != null && c.version == v && c.arity == arity && who.equals(c.actor)) {
                return c.entry;
            }
            ActionEntry e = ctx.interp.env.db.lookup(name, arity, who.getName());
            cached = new CachedLookup(v, who, arity, e);
            return e;
        }
    }

    /**
     * {@code [actor.]tsc:method(args)}: a primitive called directly, no conditions or effects. The
     * method gets exactly the arguments written ({@code tsc:tsc3(?actor, !arg)} calls
     * {@code tsc3(Symbol actor, Symbol arg)} with both); the actor prefix only chooses whose
     * primitives are looked at: the actor's agent's first, then generic ones.
     */
    static final class TscCall extends Expr {
        final String name;
        final Expr actor;
        final Expr[] args;
        private volatile CachedLookup cached;

        TscCall(String name, Expr actor, Expr[] args) {
            this.name = name;
            this.actor = actor;
            this.args = args;
        }

        @Override
        Object eval(ActionContext ctx) {
            Object[] a = evalArgs(args, ctx);
            Symbol who = actorOf(actor, ctx);
            PrimitiveEntry e = lookup(ctx, who, a.length);
            if (e == null) {
                throw ActionFailure.notFound(name);
            }
            return ctx.interp.callPrimitive(ctx, e, a, who, false);
        }

        private PrimitiveEntry lookup(ActionContext ctx, Symbol who, int arity) {
            long v = ctx.interp.env.db.getVersion();
            CachedLookup c = cached;
            if (c != null && c.version == v && c.arity == arity && who.equals(c.actor)) {
                return (PrimitiveEntry) c.entry;
            }
            PrimitiveEntry best = null;
            for (ActionEntry e : ctx.interp.env.db.getEntries(name)) {
                if (!(e instanceof PrimitiveEntry)) {
                    continue;
                }
                PrimitiveEntry p = (PrimitiveEntry) e;
                int params = p.getMethod().getParameterCount() - (p.passesContext() ? 1 : 0);
                if (params != arity || (p.getAgent() != null && !p.getAgent().equals(who.getName()))) {
                    continue; // another arity, or another agent's primitive
                }
                if (best == null || (best.getAgent() == null && p.getAgent() != null)) {
                    best = p; // the agent's own before a generic one; else the first loaded
                }
            }
            cached = new CachedLookup(v, who, arity, best);
            return best;
        }
    }

    /**
     * A call site's last lookup, in one object so that async blocks running the same node never
     * see one lookup's entry with another's actor.
     */
    private static final class CachedLookup {
        final long version;
        final Symbol actor;
        final int arity;
        final ActionEntry entry;

        CachedLookup(long version, Symbol actor, int arity, ActionEntry entry) {
            this.version = version;
            this.actor = actor;
            this.arity = arity;
            this.entry = entry;
        }
    }

    /** Builds the predicate of a goal: or obs: call; unbound variables stay free. */
    static Predicate predicateOf(String name, int nameSlot, Expr[] args, String[] varNames, ActionContext ctx) {
        Symbol[] syms = new Symbol[args.length];
        for (int i = 0; i < args.length; i++) {
            Object v = single(args[i].eval(ctx));
            syms[i] = v == null && varNames[i] != null ? new Variable(varNames[i]) : Values.toSymbol(v);
        }
        if (nameSlot >= 0) {
            // goal:!state: the variable holds the whole predicate (built at run time)
            Object v = ctx.slots[nameSlot];
            if (v == null) {
                throw ActionFailure.fail("unbound", new Symbol(name));
            }
            Symbol p = Values.toSymbol(v);
            if (p instanceof Term && args.length == 0) {
                return Predicate.of((Term) p);
            }
            return new Predicate(p.getName(), syms);
        }
        return new Predicate(name, syms);
    }

    /** {@code [actor.]goal:p(args)}: a sub-goal, reached through the goal layer. */
    static final class GoalCall extends Expr {
        final String name;
        final Expr actor;
        final Expr[] args;
        final String[] varNames;
        final int nameSlot;

        GoalCall(String name, int nameSlot, Expr actor, Expr[] args, String[] varNames) {
            this.name = name;
            this.nameSlot = nameSlot;
            this.actor = actor;
            this.args = args;
            this.varNames = varNames;
        }

        @Override
        Object eval(ActionContext ctx) {
            Predicate goal = predicateOf(name, nameSlot, args, varNames, ctx);
            Symbol who = actorOf(actor, ctx);
            GoalSolver solver = ctx.interp.env.goalSolver();
            if (solver == null) {
                throw ActionFailure.notFound("goal:" + name);
            }
            solver.achieve(ctx, goal, who);
            return Boolean.TRUE;
        }
    }

    /** {@code [actor.]obs:p(args)}: true when an observer sees p hold; free variables get bound. */
    static final class ObsCall extends Expr {
        final String name;
        final Expr actor;
        final Expr[] args;
        final String[] varNames;
        final Template template;
        final int nameSlot;

        ObsCall(String name, int nameSlot, Expr actor, Expr[] args, String[] varNames, Template template) {
            this.name = name;
            this.nameSlot = nameSlot;
            this.actor = actor;
            this.args = args;
            this.varNames = varNames;
            this.template = template;
        }

        @Override
        Object eval(ActionContext ctx) {
            Predicate p = predicateOf(name, nameSlot, args, varNames, ctx);
            List<Map<Variable, Symbol>> sol = ctx.interp.observeOnly(ctx, p);
            if (sol == null) {
                throw new ActionFailure(ActionStatus.FAIL_NOTFOUND, new Predicate("not",
                        new Predicate("found", new Predicate("observer", p))));
            }
            if (sol.isEmpty()) {
                return Boolean.FALSE;
            }
            template.bindBack(ctx.slots, ctx.code.slotTypes, sol.get(0));
            return Boolean.TRUE;
        }
    }

    /** {@code async { ... }}: starts the block concurrently on a snapshot of the variables; gives its id. */
    static final class Async extends Expr {
        final Stmt body;

        Async(Stmt body) {
            this.body = body;
        }

        @Override
        Object eval(ActionContext ctx) {
            return ctx.interp.startAsync(ctx, body);
        }
    }

    /** {@code join(id[, ms])}: the async block's final status, PROGRESS when the wait timed out. */
    static final class Join extends Expr {
        final Expr id;
        final Expr timeout;

        Join(Expr id, Expr timeout) {
            this.id = id;
            this.timeout = timeout;
        }

        @Override
        Object eval(ActionContext ctx) {
            Object v = single(id.eval(ctx));
            long ms = -1;
            if (timeout != null) {
                Object t = single(timeout.eval(ctx));
                ms = ((Number) Values.convert(t, long.class)).longValue();
            }
            long key;
            try {
                key = ((Number) Values.convert(v, long.class)).longValue();
            } catch (ClassCastException e) {
                throw ActionFailure.fail("notAnAsyncId", Values.toSymbol(v));
            }
            return ctx.interp.join(ctx, key, ms);
        }
    }
}
