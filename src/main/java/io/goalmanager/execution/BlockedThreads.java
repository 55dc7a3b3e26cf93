package io.goalmanager.execution;

import java.lang.invoke.MethodHandles;
import java.lang.invoke.VarHandle;

/**
 * The threads of one goal that are blocked in a wait that signals (cancel, timeouts, violated
 * overall conditions) must interrupt, each with the context it blocks in. An immutable array of
 * (thread, context) pairs replaced by compare-and-set: a goal blocks in one thread at a time
 * nearly always, and a one-pair array is 24 bytes where a concurrent map was about 180 (kept by
 * every sleeping goal while it sleeps, and copied by each young collection meanwhile).
 *
 * <p>A pair is added and removed by the thread that blocks; the same thread may be registered
 * twice (nested waits), and each removal takes its own pair only.
 */
final class BlockedThreads {
    private static final Object[] NONE = new Object[0];
    private static final VarHandle PAIRS;

    static {
        try {
            PAIRS = MethodHandles.lookup().findVarHandle(BlockedThreads.class, "pairs", Object[].class);
        } catch (ReflectiveOperationException e) {
            throw new ExceptionInInitializerError(e);
        }
    }

    /** Thread, context, thread, context, ...; never modified once published. */
    private volatile Object[] pairs = NONE;

    /** Registers {@code t} as blocked in {@code ctx}. */
    void add(Thread t, ActionContext ctx) {
        while (true) {
            Object[] a = pairs;
            Object[] next = java.util.Arrays.copyOf(a, a.length + 2);
            next[a.length] = t;
            next[a.length + 1] = ctx;
            if (PAIRS.compareAndSet(this, a, next)) {
                return;
            }
        }
    }

    /** Removes the last registration of {@code t} in {@code ctx} (none: nothing changes). */
    void remove(Thread t, ActionContext ctx) {
        while (true) {
            Object[] a = pairs;
            int i = a.length - 2;
            while (i >= 0 && (a[i] != t || a[i + 1] != ctx)) {
                i -= 2;
            }
            if (i < 0) {
                return;
            }
            Object[] next = NONE;
            if (a.length > 2) {
                next = new Object[a.length - 2];
                System.arraycopy(a, 0, next, 0, i);
                System.arraycopy(a, i + 2, next, i, a.length - i - 2);
            }
            if (PAIRS.compareAndSet(this, a, next)) {
                return;
            }
        }
    }

    /** Interrupts every registered thread whose context is {@code target} or under it; every one for null. */
    void interrupt(ActionContext target) {
        Object[] a = pairs;
        for (int i = 0; i < a.length; i += 2) {
            if (target == null || ((ActionContext) a[i + 1]).hasAncestorOrSelf(target)) {
                ((Thread) a[i]).interrupt();
            }
        }
    }
}
