package io.goalmanager.execution;

import io.goalmanager.action.ActionStatus;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import org.apache.logging.log4j.ThreadContext;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;

/**
 * A goal's {@code async} blocks: each runs on a goal thread of its own, on a copy of the variables
 * of the action that started it, which completes only after them ({@code join} or not).
 */
final class AsyncBlocks {
    private final ActionInterpreter interp;
    private final Map<Long, AsyncHandle> asyncs = new ConcurrentHashMap<>();

    AsyncBlocks(ActionInterpreter interp) {
        this.interp = interp;
    }

    /** Forgets every handle (after a VirtualMachineError). */
    void clear() {
        asyncs.clear();
    }

    /** Starts an async block on a copy of the variables; returns its id. */
    long start(ActionContext ctx, StmtNode body) {
        ExecutionEnvironment env = interp.env;
        long id = env.asyncIds.incrementAndGet();
        ContextRecord rec = ctx.record.child(ContextRecord.Kind.ASYNC, "async#" + id);
        ActionContext child = new ActionContext(interp, ctx, ctx.entry, ctx.code, ctx.slots.clone(), ctx.actor, rec, true);
        AsyncHandle h = new AsyncHandle(id, child);
        ctx.addAsyncChild(h);
        asyncs.put(id, h);
        String goal = String.valueOf(interp.goalId);
        rec.setStatus(ActionStatus.PROGRESS);
        env.executor.execute(interp.task(() -> {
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
                interp.abort(e);
                cond = ActionCall.errorCondition(e);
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
    void awaitChildren(ActionContext ctx) {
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
        return ctx.asyncChildren();
    }

    /** Waits for the async blocks of an action that failed or was cancelled, whatever they end with. */
    void awaitChildrenQuietly(ActionContext ctx) {
        List<AsyncHandle> kids = children(ctx);
        ExecutionEnvironment env = interp.env;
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
}
