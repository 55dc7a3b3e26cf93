package io.goalmanager.execution;

import io.goalmanager.db.ActionDatabase;
import io.goalmanager.db.ActionEntry;
import io.goalmanager.db.PrimitiveEntry;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;
import io.goalmanager.goal.ActionStatus;

import java.util.List;
import java.util.Map;

/**
 * The base of every node of a compiled script ({@link StmtNode}, {@link ExprNode}; the node
 * classes are in {@code io.goalmanager.execution.nodes}). Its protected methods are everything a
 * node may do with the running action: read and write its variables, pass the checkpoint, call
 * actions, primitives, observers and goals, start and join async blocks, raise failures and exits.
 * They are static and small, so the JIT inlines them: a node reads a variable as directly as if
 * it were in this package.
 *
 * <p>Not API: nodes are made by the script compiler only.
 */
public abstract class Node {
    protected Node() {
    }

    // ------------------------------------------------------------------ variables

    /** The variables of the running action, by slot. */
    protected static Object[] slots(ActionContext ctx) {
        return ctx.slots;
    }

    /** The declared type of a slot's variable ({@code Object} when undeclared). */
    protected static Class<?> slotType(ActionContext ctx, int slot) {
        return ctx.code.slotTypes[slot];
    }

    /** Stores {@code v} in a slot, converted to the variable's declared type ({@code badValue} failure when it cannot be). */
    protected static void store(ActionContext ctx, int slot, Object v) {
        Class<?> t = ctx.code.slotTypes[slot];
        try {
            ctx.slots[slot] = Values.convert(v, t);
        } catch (ClassCastException e) {
            throw new ActionFailure(ActionStatus.FAIL, new Predicate("badValue",
                    new Symbol(slotName(ctx, slot)), new Symbol(String.valueOf(e.getMessage()))));
        }
    }

    /** The name of a slot's variable, for messages. */
    protected static String slotName(ActionContext ctx, int slot) {
        for (Map.Entry<String, Integer> e : ctx.code.slotIndex.entrySet()) {
            if (e.getValue() == slot) {
                return e.getKey();
            }
        }
        return "#" + slot;
    }

    /** The first of several return values, or the value itself. */
    protected static Object single(Object v) {
        return MultiValue.single(v);
    }

    /** The return values of a call in order: several, one, or none (a call without value gives {@code {null}}). */
    protected static Object[] values(Object v) {
        return v instanceof MultiValue ? ((MultiValue) v).values : new Object[] {v};
    }

    /** A predicate with the values of the bound variables substituted. */
    protected static Predicate bind(Template template, ActionContext ctx) {
        return template.bind(ctx.slots);
    }

    /** Stores what a solution gives to the template's still unbound variables. */
    protected static void bindBack(Template template, ActionContext ctx, Map<Variable, Symbol> solution) {
        template.bindBack(ctx.slots, ctx.code.slotTypes, solution);
    }

    // ------------------------------------------------------------------ signals

    /** Before every step: raises a pending cancel, timeout or violated overall condition, waits while suspended. */
    protected static void checkpoint(ActionContext ctx) {
        ctx.checkpoint();
    }

    /** Starts a shielded stretch (finally, catch(CANCEL)): cancels and timeouts wait until it ends. */
    protected static void enterShield(ActionContext ctx) {
        ctx.shield++;
    }

    /** Ends a shielded stretch. */
    protected static void exitShield(ActionContext ctx) {
        ctx.shield--;
    }

    /** True for the exceptions that travel through a step unchanged: failures, exits, cancels. */
    protected static boolean isSignal(Throwable t) {
        return t instanceof ActionFailure || t instanceof ExitSignal || t instanceof CancelSignal;
    }

    /** A failure with the condition {@code reason(args)}. */
    protected static ActionFailure failure(String reason, Symbol... args) {
        return ActionFailure.fail(reason, args);
    }

    /** {@code FAIL_NOTFOUND} with {@code not(found(name))}. */
    protected static ActionFailure notFound(String name) {
        return ActionFailure.notFound(name);
    }

    /** A failure for an exception a step threw: {@code exception(Class,"message")}. */
    protected static ActionFailure failure(Throwable t) {
        return ActionFailure.exception(t);
    }

    /** {@code exit(SUCCESS)} and {@code return}: ends the current script or async block. */
    protected static RuntimeException exit(ActionStatus status, Term condition) {
        return new ExitSignal(status, condition);
    }

    // ------------------------------------------------------------------ calls

    /** The Action Database of the running goal. */
    protected static ActionDatabase database(ActionContext ctx) {
        return ctx.interp.env.db;
    }

    /** Runs an action (its whole life cycle) as a call from {@code ctx}; its return value. */
    protected static Object invoke(ActionContext ctx, ActionEntry entry, Object[] args, Symbol actor) {
        return ctx.interp.invoke(ctx, entry, args, actor);
    }

    /** Calls a primitive directly, without conditions or effects, with exactly the arguments given. */
    protected static Object callPrimitive(ActionContext ctx, PrimitiveEntry p, Object[] args, Symbol actor) {
        return ctx.interp.callPrimitive(ctx, p, args, actor, false);
    }

    /** The goal layer's solver for {@code goal:} steps, or null when there is none. */
    protected static GoalSolver goalSolver(ActionContext ctx) {
        return ctx.interp.env.goalSolver();
    }

    /** What the observers see of {@code p}, or null when none can observe it. */
    protected static List<Map<Variable, Symbol>> observe(ActionContext ctx, Predicate p) {
        return ctx.interp.observeOnly(ctx, p);
    }

    /** Starts {@code body} as an async block on a copy of the variables; its id. */
    protected static long startAsync(ActionContext ctx, StmtNode body) {
        return ctx.interp.startAsync(ctx, body);
    }

    /** Waits for an async block: its final status, PROGRESS when {@code millis} (-1: no limit) passed first. */
    protected static ActionStatus join(ActionContext ctx, long id, long millis) {
        return ctx.interp.join(ctx, id, millis);
    }
}
