package io.goalmanager.execution;

import io.goalmanager.asl.ast.Observability;
import io.goalmanager.db.ActionEntry;
import io.goalmanager.db.ObserverDatabase;
import io.goalmanager.db.PrimitiveEntry;
import io.goalmanager.db.PrimitiveInvoker;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;
import io.goalmanager.goal.ActionStatus;
import io.goalmanager.state.ChangeCause;
import io.goalmanager.state.StateMachine;
import org.apache.logging.log4j.LogManager;
import org.apache.logging.log4j.Logger;
import org.apache.logging.log4j.ThreadContext;

import java.lang.reflect.InvocationTargetException;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.Future;
import java.util.concurrent.ScheduledFuture;
import java.util.concurrent.TimeUnit;

/**
 * Runs one goal's actions: the action life cycle of {@code docs/semantics.md#lifecycle} for
 * every script and primitive called, async blocks on further threads, and the signals that reach
 * a running goal from outside (cancel, suspend, resume).
 */
public final class ActionInterpreter {
    private static final Logger TRACE = LogManager.getLogger("io.goalmanager.trace");
    private static final List<Map<Variable, Symbol>> NO = List.of();
    private static final List<Map<Variable, Symbol>> YES = List.of(Map.of());
    private static final CompiledAction ROOT_CODE = rootCode();

    final ExecutionEnvironment env;
    final long goalId;
    final StateMachine state;
    final boolean simulate;
    private final ContextRecord root;
    private final ActionContext rootContext;

    volatile boolean cancelRequested;
    volatile boolean suspendRequested;
    volatile int epoch;
    /** The VirtualMachineError that failed this goal, once one did. */
    private volatile VirtualMachineError fatal;
    final Map<Thread, ActionContext> blocked = new ConcurrentHashMap<>();
    private final Map<Long, AsyncHandle> asyncs = new ConcurrentHashMap<>();
    private final List<ActionContext> hooked = new CopyOnWriteArrayList<>();
    /** Delegated primitive calls that can pause, by the thread waiting for them. */
    private final Map<Thread, PrimitiveInvoker.Call> pausable = new ConcurrentHashMap<>();
    private volatile SuspendListener suspendListener;
    private boolean suspended;

    /** Told when the goal actually stops for a suspension and when it goes on again. */
    public interface SuspendListener {
        void suspended();

        void resumed();
    }

    /**
     * @param state    the state the goal acts on: the real one, or a copy for a simulated goal
     * @param simulate true when primitives must not be invoked (their effects are assumed)
     */
    public ActionInterpreter(ExecutionEnvironment env, long goalId, Object goalText, StateMachine state,
                             boolean simulate, Symbol actor) {
        this.env = env;
        this.goalId = goalId;
        this.state = state;
        this.simulate = simulate;
        this.root = new ContextRecord(ContextRecord.Kind.GOAL, goalText);
        this.rootContext = new ActionContext(this, null, null, ROOT_CODE, new Object[] {actor}, actor, root, false);
    }

    private static CompiledAction rootCode() {
        return new CompiledAction(null, Map.of("?actor", 0), new Class<?>[] {Symbol.class}, new int[0],
                new ExprNode[0], new int[0], new ExprNode[0], new CompiledAction.Clause[0],
                new CompiledAction.Clause[0], new CompiledAction.Clause[0], new CompiledAction.Effect[0],
                new CompiledAction.Effect[0], new CompiledAction.Effect[0], new CompiledAction.Effect[0],
                null, new ExprNode[0], new ExprNode[0], new ExprNode[0]);
    }

    public long getGoalId() {
        return goalId;
    }

    /** The state this goal acts on (a copy for a simulated goal). */
    public StateMachine getState() {
        return state;
    }

    public boolean isSimulation() {
        return simulate;
    }

    /** The goal's context tree. */
    public ContextRecord getRoot() {
        return root;
    }

    /** The context the goal's top level runs in (no action, the goal's actor). */
    public ActionContext getRootContext() {
        return rootContext;
    }

    public ExecutionEnvironment getEnvironment() {
        return env;
    }

    public void setSuspendListener(SuspendListener l) {
        this.suspendListener = l;
    }

    // ------------------------------------------------------------------ signals from outside

    /** Cancels the goal: running steps stop (blocked ones are interrupted), finally blocks and hooks run. */
    public void cancel() {
        cancelRequested = true;
        synchronized (this) {
            notifyAll();
        }
        epoch++;
        for (Thread t : blocked.keySet()) {
            t.interrupt();
        }
    }

    /** Asks the goal to stop before its next step (a running primitive finishes first). */
    public void suspend() {
        suspendRequested = true;
        epoch++;
        // a call that can pause is paused, and its waiting thread woken to stop at its checkpoint
        for (Map.Entry<Thread, PrimitiveInvoker.Call> e : pausable.entrySet()) {
            e.getValue().suspend();
            e.getKey().interrupt();
        }
    }

    /** Lets a suspended goal go on. */
    public void resume() {
        synchronized (this) {
            suspendRequested = false;
            notifyAll();
        }
        epoch++;
        for (PrimitiveInvoker.Call c : pausable.values()) {
            c.resume();
        }
    }

    public boolean isCancelRequested() {
        return cancelRequested;
    }

    /**
     * Makes every thread of this goal look at its signals at its next checkpoint (the pool asks a
     * compute-bound goal to take turns this way); costs the running goal nothing until then.
     */
    public void requestCheckpoint() {
        epoch++;
    }

    /** {@code body} as a task of this goal, which the goal threads can ask to take turns. */
    public GoalThreads.Preemptible task(Runnable body) {
        return new GoalThreads.Preemptible() {
            @Override
            public void run() {
                body.run();
            }

            @Override
            public void requestSafePoint() {
                requestCheckpoint();
            }
        };
    }

    /**
     * A VirtualMachineError ended a part of this goal: the goal fails with it. Its other threads
     * (async blocks) stop as on a cancel; the first error is kept.
     */
    void abort(VirtualMachineError e) {
        if (fatal == null) {
            fatal = e;
        }
        cancel();
    }

    /** The VirtualMachineError that failed this goal, or null. */
    public VirtualMachineError getFatalError() {
        return fatal;
    }

    /**
     * After a VirtualMachineError: lets go of what the goal still holds, so that the next goals get
     * the memory back: its context tree below the goal node (call arguments), its async handles,
     * its interrupt hooks, the locks its actions still hold.
     */
    public void releaseAfterError() {
        root.dropChildren();
        asyncs.clear();
        hooked.clear();
        env.locks.releaseAll(this);
    }

    /** Interrupts what the contexts under {@code target} are blocked in (timeouts, overall conditions). */
    void signal(ActionContext target) {
        epoch++;
        for (Map.Entry<Thread, ActionContext> e : blocked.entrySet()) {
            if (e.getValue().hasAncestorOrSelf(target)) {
                e.getKey().interrupt();
            }
        }
    }

    /** Called from a checkpoint while a suspension is requested: runs the suspend hooks once and waits. */
    void awaitResume(ActionContext ctx) {
        boolean first;
        synchronized (this) {
            if (!suspendRequested || cancelRequested) {
                return;
            }
            first = !suspended;
            suspended = true;
        }
        if (first) {
            runHooks(h -> h.code.suspendHooks);
            SuspendListener l = suspendListener;
            if (l != null) {
                l.suspended();
            }
        }
        boolean last = false;
        env.executor.beginBlocking();
        try {
            synchronized (this) {
                while (suspendRequested && !cancelRequested) {
                    try {
                        wait();
                    } catch (InterruptedException e) {
                        if (env.isClosed()) {
                            throw new CancelSignal();
                        }
                    }
                }
                if (suspended) {
                    suspended = false;
                    last = true;
                }
            }
        } finally {
            env.executor.endBlocking();
        }
        if (last && !cancelRequested) {
            runHooks(h -> h.code.resumeHooks);
            SuspendListener l = suspendListener;
            if (l != null) {
                l.resumed();
            }
        }
    }

    private void runHooks(java.util.function.Function<ActionContext, ExprNode[]> which) {
        for (ActionContext c : hooked) {
            for (ExprNode hook : which.apply(c)) {
                runHook(c, hook);
            }
        }
    }

    private void runHook(ActionContext c, ExprNode hook) {
        ActionContext h = new ActionContext(this, c, c.entry, c.code, c.slots, c.actor, c.record, true);
        h.shield = 1;
        try {
            hook.eval(h);
        } catch (RuntimeException e) {
            TRACE.warn("interrupt hook of {} failed: {}", c.entry.getName(), e.getMessage());
        }
    }

    // ------------------------------------------------------------------ running actions

    /**
     * Runs {@code entry} as a call from {@code caller}: the whole life cycle (forbidden check,
     * locks, pre and obligation conditions, always effects, body with overall conditions and
     * timeout, verification of observable effects, success or failure effects). Returns the
     * return value (a {@link MultiValue} for several), throws {@link ActionFailure}.
     */
    Object invoke(ActionContext caller, ActionEntry entry, Object[] args, Symbol actor) {
        return invoke(caller, entry, args, actor, null);
    }

    /**
     * As {@link #invoke(ActionContext, ActionEntry, Object[], Symbol)}; {@code observed} (may be
     * null) binds the variables of an observer script's {@code observes} predicate to what it is
     * asked to observe, before its conditions are checked.
     */
    private Object invoke(ActionContext caller, ActionEntry entry, Object[] args, Symbol actor,
                          Map<Variable, Symbol> observed) {
        caller.checkpoint();
        if (caller.depth + 1 > env.maxDepth) {
            throw ActionFailure.fail("stackDepthExceeded", new Symbol(String.valueOf(env.maxDepth)));
        }
        CompiledAction code = env.compiled(entry);
        Object[] slots = new Object[code.slotCount()];
        slots[0] = actor;
        ContextRecord rec = caller.record.child(ContextRecord.Kind.ACTION, new CallText(entry, actor, args));
        ActionContext ctx = new ActionContext(this, caller, entry, code, slots, actor, rec, false);
        ActionStatus status = ActionStatus.FAIL;
        Term condition = null;
        List<String> held = null;
        ScheduledFuture<?> timer = null;
        boolean failureEffects = true;
        boolean hooksRegistered = false;
        if (!env.listeners.isEmpty()) {
            tell(rec, true);
        }
        if (TRACE.isDebugEnabled()) {
            TRACE.debug("goal {} {} started", goalId, rec.getText());
        }
        try {
            bindInputs(ctx, code, args);
            if (observed != null) {
                bindObserved(ctx, code, observed);
            }
            // 1. forbidden (bad action, or effects reaching a bad state: checked again once the
            //    conditions have bound the effects' free variables)
            Term why = forbidden(ctx, code);
            if (why != null) {
                failureEffects = false;
                throw new ActionFailure(ActionStatus.FAIL_FORBIDDEN, why);
            }
            // 2. locks, FIFO
            if (!entry.getLocks().isEmpty()) {
                held = new ArrayList<>();
                for (String lock : entry.getLocks()) {
                    env.locks.acquire(ctx, lock);
                    held.add(lock);
                }
            }
            // 3. pre and obligation conditions
            Term failed = Conditions.check(ctx, code.pre, true);
            if (failed != null) {
                throw new ActionFailure(ActionStatus.FAIL_PRECONDITIONS, failed);
            }
            failed = Conditions.check(ctx, code.obligation, true);
            if (failed != null) {
                throw new ActionFailure(ActionStatus.FAIL_OBLIGATIONS, failed);
            }
            why = forbidden(ctx, code);
            if (why != null) {
                failureEffects = false;
                throw new ActionFailure(ActionStatus.FAIL_FORBIDDEN, why);
            }
            rec.setStatus(ActionStatus.APPROVED);
            if (code.cancelHooks.length + code.suspendHooks.length + code.resumeHooks.length > 0) {
                hooked.add(ctx);
                hooksRegistered = true;
            }
            // 4. always effects
            apply(ctx, code.always);
            rec.setStatus(ActionStatus.PROGRESS);
            // 5. overall conditions, watched while the body runs
            if (code.overall.length > 0) {
                failed = Conditions.check(ctx, code.overall, true);
                if (failed != null) {
                    throw new ActionFailure(ActionStatus.FAIL_OVERALLCONDITIONS, failed);
                }
                ctx.watcher = new OverallWatcher(ctx, code.overall);
                state.addListener(ctx.watcher);
            }
            // 6. timeout
            if (entry.getTimeout() > 0) {
                timer = env.timer.schedule(() -> {
                    ctx.timedOut = true;
                    signal(ctx);
                }, entry.getTimeout(), TimeUnit.MILLISECONDS);
            }
            Object result = null;
            if (code.body != null) {
                try {
                    code.body.exec(ctx);
                } catch (ExitSignal x) {
                    if (x.status != ActionStatus.SUCCESS) {
                        throw new ActionFailure(x.status, x.condition);
                    }
                }
            } else {
                result = callPrimitive(ctx, (PrimitiveEntry) entry, args, actor);
            }
            awaitChildren(ctx);
            ctx.checkpoint();
            // 7. verify observable effects, then apply success effects
            if (code.verifiesEffects) {
                rec.setStatus(ActionStatus.VERIFYING_EFFECTS);
                Term unverified = verify(ctx, code.always);
                if (unverified == null) {
                    unverified = verify(ctx, code.success);
                }
                if (unverified != null) {
                    throw new ActionFailure(ActionStatus.FAIL_POSTCONDITIONS, unverified);
                }
            }
            apply(ctx, code.success);
            status = ActionStatus.SUCCESS;
            return code.body == null ? result : results(ctx, code);
        } catch (ActionFailure f) {
            status = f.getStatus();
            condition = f.getCondition();
            if (failureEffects) {
                applyQuietly(ctx, code.failure);
            }
            throw f;
        } catch (CancelSignal c) {
            status = ActionStatus.CANCEL;
            for (ExprNode hook : code.cancelHooks) {
                runHook(ctx, hook);
            }
            applyQuietly(ctx, code.nonperf);
            throw c;
        } catch (RuntimeException e) {
            ActionFailure f = ActionFailure.exception(e);
            status = f.getStatus();
            condition = f.getCondition();
            applyQuietly(ctx, code.failure);
            throw f;
        } catch (VirtualMachineError e) {
            // fails the goal, not this step: no script code runs on the way out (no catch, finally,
            // hooks or effects: the JVM is short of memory or stack); the variables go first
            java.util.Arrays.fill(slots, null);
            status = ActionStatus.FAIL;
            abort(e);
            condition = errorCondition(e);
            throw e;
        } finally {
            if (timer != null) {
                timer.cancel(false);
            }
            if (ctx.watcher != null) {
                state.removeListener(ctx.watcher);
            }
            if (hooksRegistered) {
                hooked.remove(ctx);
            }
            if (status != ActionStatus.SUCCESS) {
                awaitChildrenQuietly(ctx);
            }
            if (held != null) {
                for (int i = held.size() - 1; i >= 0; i--) {
                    env.locks.release(ctx, held.get(i));
                }
            }
            if (env.recordBindings) {
                rec.setBindings(BoundVariables.of(ctx));
            }
            rec.end(status, condition);
            if (TRACE.isDebugEnabled()) {
                TRACE.debug("goal {} {} -> {}{} {}", goalId, rec.getText(), status,
                        condition == null ? "" : " " + condition, bindings(ctx));
            }
            if (!env.listeners.isEmpty()) {
                tell(rec, false);
            }
        }
    }

    /** The fail condition naming {@code e}, or null when even that cannot be made. */
    private static Term errorCondition(VirtualMachineError e) {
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

    /** Tells the execution listeners; one that throws is logged and does not fail the action. */
    private void tell(ContextRecord rec, boolean started) {
        for (ExecutionListener l : env.listeners) {
            try {
                if (started) {
                    l.actionStarted(this, rec);
                } else {
                    l.actionEnded(this, rec);
                }
            } catch (RuntimeException e) {
                TRACE.warn("execution listener failed: {}", e.toString());
            }
        }
    }

    /** Marks the goal's root record ended (the goal layer calls it when the goal ends). */
    public void endRoot(ActionStatus status, Term condition) {
        root.end(status, condition);
    }

    /**
     * Why the constraints forbid this action with its current bindings, or null: a bad action, or
     * a success or always effect (side effects included) that is ground and makes a bad state hold.
     * Effects with variables still free are judged once the conditions have bound them.
     */
    private Term forbidden(ActionContext ctx, CompiledAction code) {
        if (env.constraints.isEmpty()) {
            return null;
        }
        List<Term> effects = new ArrayList<>(code.always.length + code.success.length);
        for (CompiledAction.Effect e : code.always) {
            Predicate p = e.template.bind(ctx.slots);
            if (p.isGround()) {
                effects.add(p);
            }
        }
        for (CompiledAction.Effect e : code.success) {
            Predicate p = e.template.bind(ctx.slots);
            if (p.isGround()) {
                effects.add(p);
            }
        }
        return env.constraints.whyForbidden(code.entry, effects);
    }

    private void bindInputs(ActionContext ctx, CompiledAction code, Object[] args) {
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

    private void apply(ActionContext ctx, CompiledAction.Effect[] effects) {
        if (effects.length == 0) {
            return;
        }
        ChangeCause cause = null;
        for (CompiledAction.Effect e : effects) {
            Predicate p = e.template.bind(ctx.slots);
            if (!p.isGround() && !p.isNegation()) {
                TRACE.warn("goal {}: effect {} of {} has unbound variables and is not asserted", goalId, p,
                        ctx.entry.getName());
                continue;
            }
            if (cause == null) {
                cause = new ChangeCause(goalId, ctx.record::getText);
            }
            state.applyEffect(p, cause);
        }
    }

    private void applyQuietly(ActionContext ctx, CompiledAction.Effect[] effects) {
        try {
            apply(ctx, effects);
        } catch (RuntimeException e) {
            TRACE.warn("goal {}: effects of {} could not be applied: {}", goalId, ctx.entry.getName(), e.getMessage());
        }
    }

    /** Null when every observable effect is observed to hold; else the first that is not, negated. */
    private Term verify(ActionContext ctx, CompiledAction.Effect[] effects) {
        for (CompiledAction.Effect e : effects) {
            if (e.mode == Observability.INFER) {
                continue;
            }
            Predicate p = e.template.bind(ctx.slots);
            List<Map<Variable, Symbol>> seen = observeOnly(ctx, p);
            if (seen == null) {
                if (e.mode == Observability.OBSERVE && !simulate) {
                    return new Predicate("not", new Predicate("observable", p)); // flagged observable, no observer
                }
                continue; // nobody can observe it: assumed to hold
            }
            if (seen.isEmpty()) {
                return Conditions.negate(p);
            }
        }
        return null;
    }

    // ------------------------------------------------------------------ conditions and observations

    /**
     * The solutions of {@code p} (empty when it does not hold): observed when an observer exists
     * (and the mode allows), else inferred from the belief.
     */
    List<Map<Variable, Symbol>> holds(ActionContext ctx, Predicate p, Observability mode) {
        if (mode != Observability.INFER) {
            List<Map<Variable, Symbol>> seen = observeOnly(ctx, p);
            if (seen != null) {
                return seen;
            }
            if (mode == Observability.OBSERVE && !simulate) {
                return NO;
            }
        }
        if (p.isGround()) {
            return state.holds(p) ? YES : NO; // nothing to bind: the cheaper question
        }
        return state.query(p);
    }

    /**
     * Observes {@code p} ({@code not(q)}: observes q and negates): its solutions, or null when no
     * observer can observe it (always null in a simulation: primitives are not invoked).
     */
    List<Map<Variable, Symbol>> observeOnly(ActionContext ctx, Predicate p) {
        boolean negated = p.isNegation() && p.get(0) instanceof Term;
        Term q = negated ? (Term) p.get(0) : p;
        List<ObserverDatabase.Observation> observers = env.db.getObservers().find(q);
        if (observers.isEmpty() || (simulate && allPrimitive(observers))) {
            return null;
        }
        List<Map<Variable, Symbol>> result = NO;
        for (ObserverDatabase.Observation o : observers) {
            if (simulate && o.observer().isPrimitive()) {
                continue;
            }
            List<Map<Variable, Symbol>> r = callObserver(ctx, o.observer(), o.observes(), Predicate.of(q));
            if (!r.isEmpty()) {
                result = r;
                break;
            }
        }
        if (negated) {
            return result.isEmpty() ? YES : NO;
        }
        return result;
    }

    private static boolean allPrimitive(List<ObserverDatabase.Observation> list) {
        for (ObserverDatabase.Observation o : list) {
            if (!o.observer().isPrimitive()) {
                return false;
            }
        }
        return true;
    }

    @SuppressWarnings("unchecked")
    private List<Map<Variable, Symbol>> callObserver(ActionContext ctx, ActionEntry observer, Predicate pattern,
                                                     Predicate q) {
        ContextRecord rec = ctx.record.child(ContextRecord.Kind.OBSERVATION, observer.getName() + "(" + q + ")");
        Object r;
        try {
            if (observer instanceof PrimitiveEntry) {
                r = callPrimitive(ctx, (PrimitiveEntry) observer, new Object[] {q}, ctx.actor);
            } else {
                Map<Variable, Symbol> observed = new HashMap<>();
                if (!io.goalmanager.fol.Unifier.match(pattern.untyped(), q.untyped(), observed)) {
                    observed.clear();
                }
                r = MultiValue.single(invoke(ctx, observer, new Object[] {q}, ctx.actor, observed));
            }
        } catch (ActionFailure f) {
            rec.end(f.getStatus(), f.getCondition());
            TRACE.warn("goal {}: observer {} failed on {}: {}", goalId, observer.getName(), q, f.getMessage());
            return NO;
        }
        if (!(r instanceof List)) {
            rec.end(ActionStatus.FAIL_RETURNVALUE, null);
            TRACE.warn("goal {}: observer {} returned {} instead of a list of bindings", goalId, observer.getName(),
                    r == null ? "null" : r.getClass().getName());
            return NO;
        }
        List<Map<Variable, Symbol>> out = new ArrayList<>();
        for (Object m : (List<Object>) r) {
            if (!(m instanceof Map)) {
                rec.end(ActionStatus.FAIL_RETURNVALUE, null);
                return NO;
            }
            Map<Variable, Symbol> b = new HashMap<>();
            for (Map.Entry<Object, Object> e : ((Map<Object, Object>) m).entrySet()) {
                if (e.getKey() instanceof Variable && e.getValue() != null) {
                    b.put((Variable) e.getKey(), Values.toSymbol(e.getValue()));
                }
            }
            out.add(b);
        }
        rec.end(ActionStatus.SUCCESS, null);
        return out;
    }

    // ------------------------------------------------------------------ primitives

    /**
     * Calls a primitive's method on a primitive thread while the caller waits, so that cancels,
     * timeouts and violated overall conditions stop the wait (and interrupt the primitive) even
     * when the primitive ignores interrupts. Not invoked in a simulation.
     */
    Object callPrimitive(ActionContext ctx, PrimitiveEntry p, Object[] args, Symbol actor) {
        return callPrimitive(ctx, p, args, actor, p.passesActor());
    }

    /**
     * As {@link #callPrimitive(ActionContext, PrimitiveEntry, Object[], Symbol)}; {@code passActor}
     * false gives the method exactly {@code args} (a {@code tsc:} call), even when its first
     * parameter is named {@code actor}.
     */
    Object callPrimitive(ActionContext ctx, PrimitiveEntry p, Object[] args, Symbol actor, boolean passActor) {
        if (p.getInvoker() != null) {
            // a component in another process: its own side passes the actor as its method asks
            return callDelegated(ctx, p, args, actor);
        }
        java.lang.reflect.Method m = p.getMethod();
        Class<?>[] types = m.getParameterTypes();
        Object[] javaArgs = new Object[types.length];
        int k = 0;
        try {
            if (p.passesContext()) {
                javaArgs[k++] = ctx;
            }
            if (passActor) {
                javaArgs[k] = Values.convert(actor, types[k]);
                k++;
            }
            for (int i = 0; i < args.length && k < types.length; i++, k++) {
                javaArgs[k] = Values.convert(args[i], types[k]);
            }
        } catch (ClassCastException e) {
            throw new ActionFailure(ActionStatus.FAIL, new Predicate("badArgument", new Symbol(p.getName()),
                    new Symbol(String.valueOf(e.getMessage()))));
        }
        if (k < types.length) {
            throw new ActionFailure(ActionStatus.FAIL_NOTFOUND, new Predicate("missingArgument", new Symbol(p.getName())));
        }
        if (p.passesContext()) {
            return callInline(p, javaArgs);
        }
        if (simulate) {
            return defaultValue(m.getReturnType());
        }
        String goal = String.valueOf(goalId);
        Future<Object> f = env.primitives.submit(() -> {
            ThreadContext.put("goal", goal);
            try {
                return m.invoke(p.getComponent(), javaArgs);
            } finally {
                ThreadContext.remove("goal");
            }
        });
        try {
            return ctx.block(() -> {
                try {
                    return f.get();
                } catch (ExecutionException e) {
                    throw new PrimitiveFailed(e.getCause());
                }
            }, true); // the primitive runs already: a suspension waits for it to finish
        } catch (PrimitiveFailed e) {
            Throwable cause = e.getCause();
            if (cause instanceof InvocationTargetException) {
                cause = cause.getCause();
            }
            if (cause instanceof ActionFailure) {
                throw (ActionFailure) cause;
            }
            VmErrors.rethrowIfFatal(cause); // out of memory or stack on the primitive thread: fails the goal
            throw ActionFailure.exception(cause);
        } catch (RuntimeException e) {
            f.cancel(true); // cancelled, timed out, or overall conditions violated: stop the primitive
            throw e;
        }
    }

    /**
     * A primitive of a component in another process: started from this thread, waited for like a
     * method (cancels, timeouts and violated overall conditions cancel the call); a suspendable
     * call pauses while the goal is suspended.
     */
    private Object callDelegated(ActionContext ctx, PrimitiveEntry p, Object[] args, Symbol actor) {
        if (simulate) {
            return p.getReturns().isEmpty() ? null : defaultValue(p.getReturns().get(0).type().type());
        }
        PrimitiveInvoker.Call call = p.getInvoker().start(goalId, actor, args);
        Thread me = Thread.currentThread();
        if (call.isSuspendable()) {
            pausable.put(me, call);
        }
        try {
            return ctx.block(() -> {
                try {
                    return call.get();
                } catch (ExecutionException e) {
                    throw e.getCause() instanceof ActionFailure ? (ActionFailure) e.getCause()
                            : ActionFailure.exception(e.getCause());
                }
            });
        } catch (RuntimeException e) {
            call.cancel(true); // nothing when it has ended; else the component is told to stop
            throw e;
        } finally {
            if (call.isSuspendable()) {
                pausable.remove(me);
            }
        }
    }

    /** A context primitive (a built-in action): called on this thread, quick by contract. */
    private static Object callInline(PrimitiveEntry p, Object[] javaArgs) {
        try {
            return p.getMethod().invoke(p.getComponent(), javaArgs);
        } catch (InvocationTargetException e) {
            Throwable cause = e.getCause();
            if (cause instanceof ActionFailure) {
                throw (ActionFailure) cause;
            }
            if (cause instanceof CancelSignal) {
                throw (CancelSignal) cause;
            }
            VmErrors.rethrowIfFatal(cause);
            throw ActionFailure.exception(cause);
        } catch (IllegalAccessException e) {
            throw ActionFailure.exception(e);
        }
    }

    /** Carries a primitive's exception out of the blocking wait. */
    private static final class PrimitiveFailed extends RuntimeException {
        PrimitiveFailed(Throwable cause) {
            super(cause == null ? "primitive failed" : cause.toString(), cause, false, false);
        }
    }

    private static Object defaultValue(Class<?> t) {
        if (!t.isPrimitive() || t == void.class) {
            return null;
        }
        if (t == boolean.class) {
            return false;
        }
        if (t == char.class) {
            return '\0';
        }
        return Values.convert(0, t);
    }

    // ------------------------------------------------------------------ async

    /** Starts an async block on a copy of the variables; returns its id. */
    long startAsync(ActionContext ctx, StmtNode body) {
        long id = env.asyncIds.incrementAndGet();
        ContextRecord rec = ctx.record.child(ContextRecord.Kind.ASYNC, "async#" + id);
        ActionContext child = new ActionContext(this, ctx, ctx.entry, ctx.code, ctx.slots.clone(), ctx.actor, rec, true);
        AsyncHandle h = new AsyncHandle(id, child);
        synchronized (ctx.children) {
            ctx.children.add(h);
        }
        asyncs.put(id, h);
        String goal = String.valueOf(goalId);
        rec.setStatus(ActionStatus.PROGRESS);
        env.executor.execute(task(() -> {
            ThreadContext.put("goal", goal);
            ActionStatus s = ActionStatus.SUCCESS;
            Term cond = null;
            try {
                body.exec(child);
                awaitChildren(child);
            } catch (ExitSignal x) {
                s = x.status;
                cond = x.condition;
                awaitChildrenQuietly(child);
            } catch (ActionFailure f) {
                s = f.getStatus();
                cond = f.getCondition();
                awaitChildrenQuietly(child);
            } catch (CancelSignal c) {
                s = ActionStatus.CANCEL;
                awaitChildrenQuietly(child);
            } catch (RuntimeException e) {
                s = ActionStatus.FAIL;
                cond = ActionFailure.exception(e).getCondition();
            } catch (VirtualMachineError e) {
                // fails the whole goal: its other threads stop, the goal layer names the error
                java.util.Arrays.fill(child.slots, null);
                s = ActionStatus.FAIL;
                abort(e);
                cond = errorCondition(e);
                awaitChildrenQuietly(child);
            } finally {
                rec.end(s, cond);
                h.complete(s);
                ThreadContext.remove("goal");
            }
        }));
        return id;
    }

    /** Waits for an async block: its final status, or PROGRESS when {@code millis} passed first. */
    ActionStatus join(ActionContext ctx, long id, long millis) {
        AsyncHandle h = asyncs.get(id);
        if (h == null) {
            throw new ActionFailure(ActionStatus.FAIL, new Predicate("not", new Predicate("found",
                    new Predicate("async", new Symbol(String.valueOf(id))))));
        }
        ActionStatus s = ctx.block(() -> h.await(millis));
        return s == null ? ActionStatus.PROGRESS : s;
    }

    /** An action completes only after its async blocks; an un-joined failed one fails it with FAIL_CHILD. */
    private void awaitChildren(ActionContext ctx) {
        List<AsyncHandle> kids = children(ctx);
        if (kids.isEmpty()) {
            return;
        }
        AsyncHandle failed = null;
        for (AsyncHandle h : kids) {
            boolean joinedBefore = h.joined();
            ActionStatus s = ctx.block(() -> h.await(-1));
            if (s.isFailure() && !joinedBefore && failed == null) {
                failed = h;
            }
        }
        for (AsyncHandle h : kids) {
            asyncs.remove(h.id);
        }
        if (failed != null) {
            throw new ActionFailure(ActionStatus.FAIL_CHILD, new Predicate("failed",
                    new Predicate("async", new Symbol(String.valueOf(failed.id))), new Symbol(failed.status().name())));
        }
    }

    /** The async blocks {@code ctx} started so far (a copy: they may still be adding). */
    private static List<AsyncHandle> children(ActionContext ctx) {
        synchronized (ctx.children) {
            return ctx.children.isEmpty() ? List.of() : new ArrayList<>(ctx.children);
        }
    }

    private void awaitChildrenQuietly(ActionContext ctx) {
        List<AsyncHandle> kids = children(ctx);
        for (AsyncHandle h : kids) {
            while (h.status() == null) {
                try {
                    env.executor.beginBlocking();
                    try {
                        h.await(100);
                    } finally {
                        env.executor.endBlocking();
                    }
                } catch (InterruptedException e) {
                    if (env.isClosed()) {
                        return;
                    }
                }
            }
            asyncs.remove(h.id);
        }
    }

    // ------------------------------------------------------------------ entry points for the goal layer

    /** Runs an action as a step of this goal, from {@code ctx} (the root context for a goal's top level). */
    public Object runAction(ActionContext ctx, ActionEntry entry, Object[] args, Symbol actor) {
        return invoke(ctx, entry, args, actor);
    }

    /**
     * Whether {@code entry} could run now with these inputs, without running it: null when it could;
     * else the failure it would meet first, FAIL_FORBIDDEN (constraints, judged before and after the
     * conditions bind the effects) or FAIL_PRECONDITIONS / FAIL_OBLIGATIONS (with the condition).
     */
    public ActionFailure checkCandidate(ActionContext caller, ActionEntry entry, Object[] args, Symbol actor) {
        CompiledAction code = env.compiled(entry);
        Object[] slots = new Object[code.slotCount()];
        slots[0] = actor;
        ActionContext probe = new ActionContext(this, caller, entry, code, slots, actor, caller.record, false);
        try {
            bindInputs(probe, code, args);
        } catch (ActionFailure e) {
            return new ActionFailure(ActionStatus.FAIL_PRECONDITIONS, e.getCondition());
        }
        Term why = forbidden(probe, code);
        if (why != null) {
            return new ActionFailure(ActionStatus.FAIL_FORBIDDEN, why);
        }
        Term failed = Conditions.check(probe, code.pre, true);
        if (failed != null) {
            return new ActionFailure(ActionStatus.FAIL_PRECONDITIONS, failed);
        }
        failed = Conditions.check(probe, code.obligation, true);
        if (failed != null) {
            return new ActionFailure(ActionStatus.FAIL_OBLIGATIONS, failed);
        }
        why = forbidden(probe, code);
        return why == null ? null : new ActionFailure(ActionStatus.FAIL_FORBIDDEN, why);
    }

    /** True when the pre-conditions of {@code entry} hold now with these input values (nothing is bound or run). */
    public boolean preconditionsHold(ActionContext caller, ActionEntry entry, Object[] args, Symbol actor) {
        ActionFailure f = checkCandidate(caller, entry, args, actor);
        return f == null || f.getStatus() == ActionStatus.FAIL_FORBIDDEN;
    }

    /** Why {@code entry} with these inputs is forbidden by the constraints, or null. */
    public Term whyForbidden(ActionContext caller, ActionEntry entry, Object[] args, Symbol actor) {
        ActionFailure f = checkCandidate(caller, entry, args, actor);
        return f != null && f.getStatus() == ActionStatus.FAIL_FORBIDDEN ? f.getCondition() : null;
    }

    /**
     * Opens a node of {@code kind} (a plan) under {@code caller}'s node, with status PROGRESS, and
     * returns a context in the caller's scope whose action calls are recorded under that node.
     * End it with {@link #closeScope}.
     */
    public ActionContext openScope(ActionContext caller, ContextRecord.Kind kind, String text) {
        ContextRecord rec = caller.record.child(kind, text);
        rec.setStatus(ActionStatus.PROGRESS);
        // marked like an async block's context so that the scope adds no level of call depth
        return new ActionContext(this, caller, caller.entry, caller.code, caller.slots, caller.actor, rec, true);
    }

    /** Ends a node opened by {@link #openScope} with its final status and fail condition (or null). */
    public void closeScope(ActionContext scope, ActionStatus status, Term condition) {
        scope.record.end(status, condition);
    }

    /** Whether {@code goal} holds now: observed when it can be, else inferred. */
    public boolean goalHolds(ActionContext ctx, Predicate goal) {
        return !holds(ctx, goal, Observability.DEFAULT).isEmpty();
    }
}
