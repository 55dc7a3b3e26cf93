package io.goalmanager.execution;

import java.util.ArrayDeque;
import java.util.HashMap;
import java.util.Map;

/**
 * Named resource locks ({@code locks : motionLock;}). A lock is held by one action at a time;
 * others wait in arrival order (FIFO). An action already holding a lock through one of its
 * callers (or the action that started its async block) takes it again without waiting.
 */
final class LockManager {
    private static final class Lock {
        ActionContext owner;
        int holds;
        final ArrayDeque<ActionContext> waiting = new ArrayDeque<>();
    }

    private final Map<String, Lock> locks = new HashMap<>();

    /** Blocks until {@code ctx} holds {@code name}; interruptible through the context's blocking rules. */
    void acquire(ActionContext ctx, String name) {
        Lock lock;
        synchronized (this) {
            lock = locks.computeIfAbsent(name, k -> new Lock());
            if (lock.owner == null && lock.waiting.isEmpty()) {
                lock.owner = ctx;
                lock.holds = 1;
                return;
            }
            if (lock.owner != null && ctx.hasAncestorOrSelf(lock.owner)) {
                lock.holds++;
                return;
            }
            lock.waiting.addLast(ctx);
        }
        final Lock l = lock;
        try {
            ctx.block(() -> {
                synchronized (this) {
                    while (!(l.owner == null && l.waiting.peekFirst() == ctx)) {
                        wait();
                    }
                    l.waiting.pollFirst();
                    l.owner = ctx;
                    l.holds = 1;
                    notifyAll();
                }
                return null;
            });
        } catch (RuntimeException e) {
            synchronized (this) {
                if (l.owner != ctx) {
                    l.waiting.remove(ctx);
                    notifyAll();
                }
            }
            throw e;
        }
    }

    /**
     * Releases every lock the actions of {@code interp} hold or wait for: after a VirtualMachineError,
     * when the goal's own release on the way out may not have run.
     */
    synchronized void releaseAll(ActionInterpreter interp) {
        boolean changed = false;
        for (java.util.Iterator<Map.Entry<String, Lock>> it = locks.entrySet().iterator(); it.hasNext(); ) {
            Lock lock = it.next().getValue();
            changed |= lock.waiting.removeIf(c -> c.interp == interp);
            if (lock.owner != null && lock.owner.interp == interp) {
                lock.owner = null;
                lock.holds = 0;
                changed = true;
            }
            if (lock.owner == null && lock.waiting.isEmpty()) {
                it.remove();
            }
        }
        if (changed) {
            notifyAll();
        }
    }

    /** Releases one hold of {@code name} by {@code ctx} (or by the caller it took it through). */
    synchronized void release(ActionContext ctx, String name) {
        Lock lock = locks.get(name);
        if (lock == null || lock.owner == null) {
            return;
        }
        if (lock.owner == ctx || ctx.hasAncestorOrSelf(lock.owner)) {
            if (--lock.holds == 0) {
                lock.owner = null;
                if (lock.waiting.isEmpty()) {
                    locks.remove(name);
                }
                notifyAll();
            }
        }
    }
}
