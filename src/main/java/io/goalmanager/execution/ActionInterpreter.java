package io.goalmanager.execution;

import io.goalmanager.action.ActionStatus;
import io.goalmanager.asl.ast.Observability;
import io.goalmanager.db.ActionEntry;
import io.goalmanager.db.PrimitiveEntry;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;
import io.goalmanager.state.StateMachine;
import org.apache.logging.log4j.LogManager;
import org.apache.logging.log4j.Logger;
import org.apache.logging.log4j.ThreadContext;

import java.util.List;
import java.util.Map;

/**
 * Runs one goal's actions: the action life cycle of {@code docs/semantics.md#lifecycle} for
 * every script and primitive called, async blocks on further threads, and the signals that reach
 * a running goal from outside (cancel, suspend, resume).
 */
public final class ActionInterpreter {
    private static final Logger TRACE = LogManager.getLogger("io.goalmanager.trace");
    private static final CompiledAction ROOT_CODE = rootCode();

    final ExecutionEnvironment env;
    final long goalId;
    /**
     * Not final: an ended simulated goal lets go of its copy ({@link #releaseState()}), which else
     * keeps every page the real belief rewrote after the copy. Written once, after the goal's end.
     */
    StateMachine state;
    final boolean simulate;
    private final ContextRecord root;
    private final Symbol actor;
    /**
     * Made on first use by the goal's thread (see {@link #getRootContext()}), not by the submitting
     * thread: read at every step's checkpoint, it then sits in the goal thread's cache, not in a
     * line the goal thread must first fetch from the submitter's core.
     */
    private volatile ActionContext rootContext;

    volatile boolean cancelRequested;
    volatile boolean suspendRequested;
    volatile int epoch;
    /** The VirtualMachineError that failed this goal, once one did. */
    private volatile VirtualMachineError fatal;
    // Made on first use (see parts()): a small goal never blocks, starts an async block, registers
    // interrupt hooks or calls a primitive, and four maps and lists per goal were most of its bytes.
    private volatile BlockedThreads blocked;
    private volatile AsyncBlocks async;
    private volatile InterruptHooks hooks;
    private volatile PrimitiveCalls primitives;
    private volatile SuspendListener suspendListener;
    private boolean suspended;
    /** Set once a script of this goal logged a line: the log4j context of its thread then names the goal. */
    volatile boolean logged;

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
        this.actor = actor;
    }

    private static CompiledAction rootCode() {
        return CompiledAction.builder(null).slots(Map.of("?actor", 0), new Class<?>[] {Symbol.class}).build();
    }

    public long getGoalId() {
        return goalId;
    }

    /** The state this goal acts on (a copy for a simulated goal); null once {@link #releaseState() released}. */
    public StateMachine getState() {
        return state;
    }

    /**
     * Lets go of the state after the goal has ended, so that a simulated goal's copy can be
     * collected while the goal stays listed; {@link #getState()} answers null from then on. The
     * state is not closed: whoever still holds it may go on reading it.
     */
    public void releaseState() {
        state = null;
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
        ActionContext c = rootContext;
        return c != null ? c
                : install(ROOT_CONTEXT, new ActionContext(this, null, null, ROOT_CODE, new Object[] {actor}, actor, root, false));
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
        BlockedThreads b = blocked;
        if (b != null) {
            b.interrupt(null);
        }
    }

    /** Asks the goal to stop before its next step (a running primitive finishes first). */
    public void suspend() {
        suspendRequested = true;
        epoch++;
        // a call that can pause is paused, and its waiting thread woken to stop at its checkpoint
        PrimitiveCalls p = primitives;
        if (p != null) {
            p.suspend();
        }
    }

    /** Lets a suspended goal go on. */
    public void resume() {
        synchronized (this) {
            suspendRequested = false;
            notifyAll();
        }
        epoch++;
        PrimitiveCalls p = primitives;
        if (p != null) {
            p.resume();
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
        AsyncBlocks a = async;
        if (a != null) {
            a.clear();
        }
        InterruptHooks h = hooks;
        if (h != null) {
            h.clear();
        }
        env.locks.releaseAll(this);
    }

    /** Interrupts what the contexts under {@code target} are blocked in (timeouts, overall conditions). */
    void signal(ActionContext target) {
        epoch++;
        BlockedThreads b = blocked;
        if (b != null) {
            b.interrupt(target);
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
            runHooks(true);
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
            runHooks(false);
            SuspendListener l = suspendListener;
            if (l != null) {
                l.resumed();
            }
        }
    }

    /** Runs the suspend (or resume) hooks of every registered action. */
    private void runHooks(boolean suspend) {
        InterruptHooks h = hooks;
        if (h != null) {
            h.runAll(suspend ? c -> c.code.suspendHooks : c -> c.code.resumeHooks);
        }
    }

    // ------------------------------------------------------------------ parts made on first use
    // Set by compare-and-set (no lock, no extra object per goal): the goal's own threads make them,
    // signals from outside read the volatile fields and skip a null one.

    private static final java.lang.invoke.VarHandle BLOCKED = field("blocked", BlockedThreads.class);
    private static final java.lang.invoke.VarHandle ASYNC = field("async", AsyncBlocks.class);
    private static final java.lang.invoke.VarHandle HOOKS = field("hooks", InterruptHooks.class);
    private static final java.lang.invoke.VarHandle PRIMITIVES = field("primitives", PrimitiveCalls.class);
    private static final java.lang.invoke.VarHandle ROOT_CONTEXT = field("rootContext", ActionContext.class);

    private static java.lang.invoke.VarHandle field(String name, Class<?> type) {
        try {
            return java.lang.invoke.MethodHandles.lookup().findVarHandle(ActionInterpreter.class, name, type);
        } catch (ReflectiveOperationException e) {
            throw new ExceptionInInitializerError(e);
        }
    }

    /** {@code made} unless another thread set the field first (then the one it set). */
    private <T> T install(java.lang.invoke.VarHandle field, T made) {
        Object witness = field.compareAndExchange(this, null, made);
        @SuppressWarnings("unchecked")
        T t = witness == null ? made : (T) witness;
        return t;
    }

    /** The threads of this goal blocked in a wait that signals must interrupt. */
    BlockedThreads blocked() {
        BlockedThreads b = blocked;
        return b != null ? b : install(BLOCKED, new BlockedThreads());
    }

    AsyncBlocks async() {
        AsyncBlocks a = async;
        return a != null ? a : install(ASYNC, new AsyncBlocks(this));
    }

    InterruptHooks hooks() {
        InterruptHooks h = hooks;
        return h != null ? h : install(HOOKS, new InterruptHooks(this));
    }

    private PrimitiveCalls primitives() {
        PrimitiveCalls p = primitives;
        return p != null ? p : install(PRIMITIVES, new PrimitiveCalls(this));
    }

    /** An action completes only after its async blocks (see {@link AsyncBlocks#awaitChildren}). */
    void awaitAsyncChildren(ActionContext ctx, boolean quietly) {
        if (!ctx.hasAsyncChildren()) {
            return; // none started: nothing to wait for (and no AsyncBlocks to make)
        }
        if (quietly) {
            async().awaitChildrenQuietly(ctx);
        } else {
            async().awaitChildren(ctx);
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
    Object invoke(ActionContext caller, ActionEntry entry, Object[] args, Symbol actor, Map<Variable, Symbol> observed) {
        caller.checkpoint();
        checkDepth(caller);
        ActionCall call = new ActionCall(this, caller, entry, args, actor);
        try {
            call.bindInputs(observed);
            call.checkNotForbidden();
            call.acquireLocks();
            call.checkConditions();
            call.checkNotForbidden(); // again: the conditions have bound the effects' free variables
            call.approve();
            call.applyAlwaysEffects();
            call.watchOverallConditions();
            call.startTimeout();
            call.runBodyOrPrimitive();
            call.awaitAsyncBlocks();
            call.verifyEffects();
            return call.succeed();
        } catch (ActionFailure f) {
            throw call.failed(f);
        } catch (CancelSignal c) {
            throw call.cancelled(c);
        } catch (RuntimeException e) {
            throw call.crashed(e);
        } catch (VirtualMachineError e) {
            throw call.aborted(e);
        } finally {
            call.end();
        }
    }

    /** A call nested deeper than {@code maxDepth} fails instead of overflowing the stack. */
    private void checkDepth(ActionContext caller) {
        if (caller.depth + 1 > env.maxDepth) {
            throw ActionFailure.fail("stackDepthExceeded", new Symbol(String.valueOf(env.maxDepth)));
        }
    }

    /** Tells the execution listeners; one that throws is logged and does not fail the action. */
    void tell(ContextRecord rec, boolean started) {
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

    /**
     * Takes the goal id off the calling thread's log4j context, where a script's log line put it
     * (the goal layer calls it when a goal thread is done with the goal). Only when the goal
     * logged: asking log4j's context about a thread that never used it gives that thread a
     * thread-local map (about 150 bytes for each new goal thread).
     */
    public void clearLogContext() {
        if (logged && ThreadContext.containsKey("goal")) {
            ThreadContext.remove("goal");
        }
    }

    /** Marks the goal's root record ended (the goal layer calls it when the goal ends). */
    public void endRoot(ActionStatus status, Term condition) {
        root.end(status, condition);
    }

    // ------------------------------------------------------------------ what the nodes and conditions call

    /** The solutions of {@code p} (empty when it does not hold): observed when it can be, else inferred. */
    List<Map<Variable, Symbol>> holds(ActionContext ctx, Predicate p, Observability mode) {
        return Observations.holds(this, ctx, p, mode);
    }

    /** Observes {@code p}: its solutions, or null when no observer can observe it. */
    List<Map<Variable, Symbol>> observeOnly(ActionContext ctx, Predicate p) {
        return Observations.observeOnly(this, ctx, p);
    }

    /** Calls a primitive (the actor passed as its method asks); see {@link PrimitiveCalls}. */
    Object callPrimitive(ActionContext ctx, PrimitiveEntry p, Object[] args, Symbol actor) {
        return primitives().call(ctx, p, args, actor, p.passesActor());
    }

    /** As {@link #callPrimitive(ActionContext, PrimitiveEntry, Object[], Symbol)}; {@code passActor} false for {@code tsc:}. */
    Object callPrimitive(ActionContext ctx, PrimitiveEntry p, Object[] args, Symbol actor, boolean passActor) {
        return primitives().call(ctx, p, args, actor, passActor);
    }

    /** Starts an async block on a copy of the variables; returns its id. */
    long startAsync(ActionContext ctx, StmtNode body) {
        return async().start(ctx, body);
    }

    /** Waits for an async block: its final status, or PROGRESS when {@code millis} passed first. */
    ActionStatus join(ActionContext ctx, long id, long millis) {
        return async().join(ctx, id, millis);
    }

    // ------------------------------------------------------------------ entry points for the goal layer

    /** Runs an action as a step of this goal, from {@code ctx} (the root context for a goal's top level). */
    public Object runAction(ActionContext ctx, ActionEntry entry, Object[] args, Symbol actor) {
        return invoke(ctx, entry, args, actor, null); // not through the 4-argument one: a frame less under a sleep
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
            ActionCall.bindInputs(probe, code, args);
        } catch (ActionFailure e) {
            return new ActionFailure(ActionStatus.FAIL_PRECONDITIONS, e.getCondition());
        }
        Term why = Effects.forbidden(this, probe, code);
        if (why != null) {
            return new ActionFailure(ActionStatus.FAIL_FORBIDDEN, why);
        }
        ActionFailure unmet = ActionCall.unmetCondition(probe, code);
        if (unmet != null) {
            return unmet;
        }
        why = Effects.forbidden(this, probe, code);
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
