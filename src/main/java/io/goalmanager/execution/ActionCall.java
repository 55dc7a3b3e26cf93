package io.goalmanager.execution;

import io.goalmanager.action.ActionStatus;
import io.goalmanager.action.Values;
import io.goalmanager.db.ActionEntry;
import io.goalmanager.db.PrimitiveEntry;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;
import org.apache.logging.log4j.LogManager;
import org.apache.logging.log4j.Logger;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ScheduledFuture;
import java.util.concurrent.TimeUnit;

/**
 * One call of an action in progress: the steps of its life cycle, in the order
 * {@link ActionInterpreter#invoke} runs them, and what it must undo when it ends (locks, the
 * timeout, the overall-condition watcher, the hook registration). Used by one thread.
 */
final class ActionCall {
    private static final Logger TRACE = LogManager.getLogger("io.goalmanager.trace");

    private final ActionInterpreter interp;
    private final ActionEntry entry;
    private final CompiledAction code;
    private final Object[] args;
    private final Symbol actor;
    private final ActionContext ctx;
    private final ContextRecord rec;
    private ActionStatus status = ActionStatus.FAIL;
    private Term condition;
    private List<String> held;
    private ScheduledFuture<?> timer;
    /** False once the constraints forbid the action: a forbidden action changes nothing. */
    private boolean failureEffects = true;
    private boolean hooksRegistered;
    private Object result;
    /** The success effects as verifyEffects bound them (an inferred one's entry null), for succeed. */
    private Predicate[] verifiedSuccess;

    /** Opens the call's node in the context tree under {@code caller}'s and tells the listeners. */
    ActionCall(ActionInterpreter interp, ActionContext caller, ActionEntry entry, Object[] args, Symbol actor) {
        this.interp = interp;
        this.entry = entry;
        this.args = args;
        this.actor = actor;
        this.code = interp.env.compiled(entry);
        Object[] slots = new Object[code.slotCount()];
        slots[0] = actor;
        this.rec = caller.record.child(ContextRecord.Kind.ACTION, new CallText(entry, actor, args));
        this.ctx = new ActionContext(interp, caller, entry, code, slots, actor, rec, false);
        if (!interp.env.listeners.isEmpty()) {
            interp.tell(rec, true);
        }
        if (TRACE.isDebugEnabled()) {
            TRACE.debug("goal {} {} started", interp.goalId, rec.getText());
        }
    }

    /** The input roles (defaults for those not given) and, for an observer script, what it is asked about. */
    void bindInputs(Map<Variable, Symbol> observed) {
        bindInputs(ctx, code, args);
        if (observed != null) {
            bindObserved(ctx, code, observed);
        }
    }

    /** A bad action, or effects that would make a bad state hold: {@code FAIL_FORBIDDEN}, no effects. */
    void checkNotForbidden() {
        Term why = Effects.forbidden(interp, ctx, code);
        if (why != null) {
            failureEffects = false;
            throw new ActionFailure(ActionStatus.FAIL_FORBIDDEN, why);
        }
    }

    /** The action's locks, in their order, each in FIFO order of the callers waiting for it. */
    void acquireLocks() {
        if (!entry.getLocks().isEmpty()) {
            held = new ArrayList<>();
            for (String lock : entry.getLocks()) {
                interp.env.locks.acquire(ctx, lock);
                held.add(lock);
            }
        }
    }

    /** Pre and obligation conditions; the first solution binds their free variables. */
    void checkConditions() {
        ActionFailure unmet = unmetCondition(ctx, code);
        if (unmet != null) {
            throw unmet;
        }
    }

    /** The first pre or obligation condition that does not hold, as its failure; null when all hold. */
    static ActionFailure unmetCondition(ActionContext ctx, CompiledAction code) {
        Term failed = Conditions.check(ctx, code.pre, true);
        if (failed != null) {
            return new ActionFailure(ActionStatus.FAIL_PRECONDITIONS, failed);
        }
        failed = Conditions.check(ctx, code.obligation, true);
        if (failed != null) {
            return new ActionFailure(ActionStatus.FAIL_OBLIGATIONS, failed);
        }
        return null;
    }

    /** {@code APPROVED}; from here the action's interrupt hooks answer signals. */
    void approve() {
        rec.setStatus(ActionStatus.APPROVED);
        if (code.cancelHooks.length + code.suspendHooks.length + code.resumeHooks.length > 0) {
            interp.hooks().add(ctx);
            hooksRegistered = true;
        }
    }

    /** The always effects, then {@code PROGRESS}. */
    void applyAlwaysEffects() {
        Effects.apply(interp, ctx, code.always);
        rec.setStatus(ActionStatus.PROGRESS);
    }

    /** Overall conditions must hold now, and are watched on every change of the state until the end. */
    void watchOverallConditions() {
        if (code.overall.length > 0) {
            Term failed = Conditions.check(ctx, code.overall, true);
            if (failed != null) {
                throw new ActionFailure(ActionStatus.FAIL_OVERALLCONDITIONS, failed);
            }
            ctx.watcher = new OverallWatcher(ctx, code.overall);
            interp.state.addListener(ctx.watcher);
        }
    }

    /** The action's timeout, which interrupts it (and what it calls) when it passes. */
    void startTimeout() {
        if (entry.getTimeout() > 0) {
            timer = interp.env.timer.schedule(() -> {
                ctx.timedOut = true;
                interp.signal(ctx);
            }, entry.getTimeout(), TimeUnit.MILLISECONDS);
        }
    }

    /** The script's body ({@code exit} with a failure fails the action), or the primitive's method. */
    void runBodyOrPrimitive() {
        if (code.body != null) {
            try {
                code.body.exec(ctx);
            } catch (ExitSignal x) {
                if (x.status != ActionStatus.SUCCESS) {
                    throw new ActionFailure(x.status, x.condition);
                }
            }
        } else {
            result = interp.callPrimitive(ctx, (PrimitiveEntry) entry, args, actor);
        }
    }

    /** The action's async blocks end first; then a signal that came meanwhile ends the action. */
    void awaitAsyncBlocks() {
        interp.awaitAsyncChildren(ctx, false);
        ctx.checkpoint();
    }

    /** Observable always and success effects must be observed to hold: else {@code FAIL_POSTCONDITIONS}. */
    void verifyEffects() {
        if (code.verifiesEffects) {
            rec.setStatus(ActionStatus.VERIFYING_EFFECTS);
            Term unverified = Effects.verify(interp, ctx, code.always, null);
            if (unverified == null && code.success.length > 0) {
                // nothing runs between this and succeed(): the slots, hence the bound effects, stay
                verifiedSuccess = new Predicate[code.success.length];
                unverified = Effects.verify(interp, ctx, code.success, verifiedSuccess);
            }
            if (unverified != null) {
                throw new ActionFailure(ActionStatus.FAIL_POSTCONDITIONS, unverified);
            }
        }
    }

    /** The success effects; the call's value (the primitive's, or the script's return roles). */
    Object succeed() {
        Effects.apply(interp, ctx, code.success, verifiedSuccess);
        status = ActionStatus.SUCCESS;
        return code.body == null ? result : results(ctx, code);
    }

    /** A failure: the failure effects (none for a forbidden action); returns {@code f} to rethrow. */
    ActionFailure failed(ActionFailure f) {
        status = f.getStatus();
        condition = f.getCondition();
        if (failureEffects) {
            Effects.applyQuietly(interp, ctx, code.failure);
        }
        return f;
    }

    /** A Java exception out of a step: a failure naming it, with the failure effects. */
    ActionFailure crashed(RuntimeException e) {
        ActionFailure f = ActionFailure.exception(e);
        status = f.getStatus();
        condition = f.getCondition();
        Effects.applyQuietly(interp, ctx, code.failure);
        return f;
    }

    /** A cancel: the action's cancel hooks, then its nonperf effects; returns {@code c} to rethrow. */
    CancelSignal cancelled(CancelSignal c) {
        status = ActionStatus.CANCEL;
        for (ExprNode hook : code.cancelHooks) {
            interp.hooks().run(ctx, hook);
        }
        Effects.applyQuietly(interp, ctx, code.nonperf);
        return c;
    }

    /**
     * A VirtualMachineError fails the goal, not this step: no script code runs on the way out (no
     * catch, finally, hooks or effects: the JVM is short of memory or stack); the variables go first.
     */
    VirtualMachineError aborted(VirtualMachineError e) {
        java.util.Arrays.fill(ctx.slots, null);
        status = ActionStatus.FAIL;
        interp.abort(e);
        condition = errorCondition(e);
        return e;
    }

    /** However the call ended: undoes what it set up, ends its node, traces and tells the listeners. */
    void end() {
        if (timer != null) {
            timer.cancel(false);
        }
        if (ctx.watcher != null) {
            interp.state.removeListener(ctx.watcher);
        }
        if (hooksRegistered) {
            interp.hooks().remove(ctx);
        }
        if (status != ActionStatus.SUCCESS) {
            interp.awaitAsyncChildren(ctx, true);
        }
        if (held != null) {
            for (int i = held.size() - 1; i >= 0; i--) {
                interp.env.locks.release(ctx, held.get(i));
            }
        }
        if (interp.env.recordBindings) {
            rec.setBindings(BoundVariables.of(ctx));
        }
        rec.end(status, condition);
        if (TRACE.isDebugEnabled()) {
            TRACE.debug("goal {} {} -> {}{} {}", interp.goalId, rec.getText(), status,
                    condition == null ? "" : " " + condition, bindings(ctx));
        }
        if (!interp.env.listeners.isEmpty()) {
            interp.tell(rec, false);
        }
    }

    // ------------------------------------------------------------------ binding roles

    static void bindInputs(ActionContext ctx, CompiledAction code, Object[] args) {
        Object[] slots = ctx.slots;
        int[] in = code.inputSlots;
        for (int i = 0; i < in.length; i++) {
            Object v;
            if (i < args.length) {
                v = args[i];
            } else if (code.inputDefaults[i] != null) {
                v = MultiValue.single(code.inputDefaults[i].eval(ctx));
            } else {
                throw new ActionFailure(ActionStatus.FAIL_NOTFOUND, new Predicate("missingArgument",
                        new Symbol(code.entry.getName()), new Symbol(code.entry.getInputs().get(i).name())));
            }
            slots[in[i]] = convertArg(code, code.entry.getInputs().get(i).name(), v, code.slotTypes[in[i]]);
        }
        for (int i = 0; i < code.returnSlots.length; i++) {
            if (code.returnDefaults[i] != null) {
                slots[code.returnSlots[i]] = convertArg(code, code.entry.getReturns().get(i).name(),
                        MultiValue.single(code.returnDefaults[i].eval(ctx)), code.slotTypes[code.returnSlots[i]]);
            }
        }
    }

    /**
     * An observer script declared {@code observes : touching(!arg)} and is asked about
     * {@code touching(mug)}: {@code !arg} is mug. Asked about {@code touching(!x)} with the caller's
     * {@code !x} free, {@code !arg} holds that variable, so that the script can return a binding
     * for it ({@code op:put(!bindings, !arg, mug)}).
     */
    private static void bindObserved(ActionContext ctx, CompiledAction code, Map<Variable, Symbol> observed) {
        for (Map.Entry<Variable, Symbol> e : observed.entrySet()) {
            Integer slot = code.slotIndex.get(e.getKey().getName());
            if (slot != null && ctx.slots[slot] == null) {
                try {
                    ctx.slots[slot] = Values.convert(e.getValue(), code.slotTypes[slot]);
                } catch (ClassCastException ignored) {
                    ctx.slots[slot] = e.getValue();
                }
            }
        }
    }

    private static Object convertArg(CompiledAction code, String role, Object v, Class<?> type) {
        try {
            return Values.convert(v, type);
        } catch (ClassCastException e) {
            throw new ActionFailure(ActionStatus.FAIL, new Predicate("badArgument", new Symbol(code.entry.getName()),
                    new Symbol(role), new Symbol(String.valueOf(e.getMessage()))));
        }
    }

    private static Object results(ActionContext ctx, CompiledAction code) {
        int[] r = code.returnSlots;
        if (r.length == 0) {
            return null;
        }
        if (r.length == 1) {
            return ctx.slots[r[0]];
        }
        Object[] out = new Object[r.length];
        for (int i = 0; i < r.length; i++) {
            out[i] = ctx.slots[r[i]];
        }
        return new MultiValue(out);
    }

    // ------------------------------------------------------------------ texts

    /** The fail condition naming {@code e}, or null when even that cannot be made. */
    static Term errorCondition(VirtualMachineError e) {
        try {
            return VmErrors.condition(e);
        } catch (VirtualMachineError again) {
            return null;
        }
    }

    /** The bound variables of an action, for the trace: {@code {?to=kitchen, !start=hallway}}. */
    private static String bindings(ActionContext ctx) {
        StringBuilder sb = new StringBuilder("{");
        for (Map.Entry<String, Integer> e : new java.util.TreeMap<>(ctx.code.slotIndex).entrySet()) {
            Object v = ctx.slots[e.getValue()];
            if (v == null || e.getKey().equals("?actor")) {
                continue;
            }
            String text = Values.print(v);
            if (text.length() > 60) {
                text = text.substring(0, 57) + "...";
            }
            sb.append(sb.length() > 1 ? ", " : "").append(e.getKey()).append('=').append(text);
        }
        return sb.append('}').toString();
    }

    /** The text of a call, {@code walk(self,kitchen)}, made only when someone reads it. */
    private static final class CallText {
        private final ActionEntry entry;
        private final Symbol actor;
        private final Object[] args;

        CallText(ActionEntry entry, Symbol actor, Object[] args) {
            this.entry = entry;
            this.actor = actor;
            this.args = args.clone();
        }

        @Override
        public String toString() {
            StringBuilder sb = new StringBuilder(entry.getName()).append('(').append(Values.print(actor));
            for (Object a : args) {
                sb.append(',').append(Values.toSymbol(a));
            }
            return sb.append(')').toString();
        }
    }
}
