package io.goalmanager.execution;

import org.apache.logging.log4j.LogManager;
import org.apache.logging.log4j.Logger;

import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.Function;

/**
 * The {@code onInterrupt} hooks of a goal's running actions: an action with hooks is registered
 * from its approval to its end; a cancel runs the cancelled action's own cancel hooks, a suspension
 * and a resumption run the hooks of every registered action.
 */
final class InterruptHooks {
    private static final Logger TRACE = LogManager.getLogger("io.goalmanager.trace");
    private final ActionInterpreter interp;
    private final List<ActionContext> hooked = new CopyOnWriteArrayList<>();

    InterruptHooks(ActionInterpreter interp) {
        this.interp = interp;
    }

    void add(ActionContext ctx) {
        hooked.add(ctx);
    }

    void remove(ActionContext ctx) {
        hooked.remove(ctx);
    }

    void clear() {
        hooked.clear();
    }

    /** Runs the hooks {@code which} gives, of every registered action. */
    void runAll(Function<ActionContext, ExprNode[]> which) {
        for (ActionContext c : hooked) {
            for (ExprNode hook : which.apply(c)) {
                run(c, hook);
            }
        }
    }

    /** Runs one hook in the scope of its action, shielded from the signal that calls it; a failure is logged. */
    void run(ActionContext c, ExprNode hook) {
        ActionContext h = new ActionContext(interp, c, c.entry, c.code, c.slots, c.actor, c.record, true);
        h.shield = 1;
        try {
            hook.eval(h);
        } catch (RuntimeException e) {
            TRACE.warn("interrupt hook of {} failed: {}", c.entry.getName(), e.getMessage());
        }
    }
}
