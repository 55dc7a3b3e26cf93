package io.goalmanager.execution;

import io.goalmanager.action.ActionStatus;
import io.goalmanager.action.Values;
import io.goalmanager.db.PrimitiveEntry;
import io.goalmanager.db.PrimitiveInvoker;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import org.apache.logging.log4j.ThreadContext;

import java.lang.reflect.InvocationTargetException;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.Future;

/**
 * A goal's calls of primitives: Java methods of components (on a primitive thread while the goal's
 * thread waits, or inline for a {@code CallContext} primitive) and primitives of components in
 * other processes (delegated to their {@link PrimitiveInvoker}). Not invoked in a simulation.
 */
final class PrimitiveCalls {
    private final ActionInterpreter interp;
    /** Delegated primitive calls that can pause, by the thread waiting for them. */
    private final Map<Thread, PrimitiveInvoker.Call> pausable = new ConcurrentHashMap<>();

    PrimitiveCalls(ActionInterpreter interp) {
        this.interp = interp;
    }

    /**
     * Pauses the calls that can pause, and wakes their waiting threads to stop at their checkpoint.
     * Called after the goal's suspension flag is set; under the lock that {@link #resume()} and a
     * call's registration take, so the component's last message is always the flag's last state.
     */
    synchronized void suspend() {
        for (Map.Entry<Thread, PrimitiveInvoker.Call> e : pausable.entrySet()) {
            e.getValue().suspend();
            e.getKey().interrupt();
        }
    }

    /** Lets paused calls go on; called after the goal's suspension flag is cleared. */
    synchronized void resume() {
        for (PrimitiveInvoker.Call c : pausable.values()) {
            c.resume();
        }
    }

    /**
     * Registers a started call that can pause. A suspension that came after the call was started
     * but before it was registered found nothing to pause: it is passed on here, else the call
     * would go on while its goal is SUSPENDED (the goal thread can be descheduled or unmounted
     * between sending the call and this, long enough for the component to take several steps).
     */
    private synchronized void register(Thread waiter, PrimitiveInvoker.Call call) {
        pausable.put(waiter, call);
        if (interp.suspendRequested && !interp.isCancelRequested()) {
            call.suspend();
        }
    }

    /**
     * Calls a primitive's method on a primitive thread while the caller waits, so that cancels,
     * timeouts and violated overall conditions stop the wait (and interrupt the primitive) even
     * when the primitive ignores interrupts. {@code passActor} false gives the method exactly
     * {@code args} (a {@code tsc:} call), even when its first parameter is named {@code actor}.
     */
    Object call(ActionContext ctx, PrimitiveEntry p, Object[] args, Symbol actor, boolean passActor) {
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
        if (interp.simulate) {
            return defaultValue(m.getReturnType());
        }
        String goal = String.valueOf(interp.goalId);
        Future<Object> f = interp.env.primitives.submit(() -> {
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
        if (interp.simulate) {
            return p.getReturns().isEmpty() ? null : defaultValue(p.getReturns().get(0).type().type());
        }
        PrimitiveInvoker.Call call = p.getInvoker().start(interp.goalId, actor, args);
        Thread me = Thread.currentThread();
        if (call.isSuspendable()) {
            register(me, call);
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
}
