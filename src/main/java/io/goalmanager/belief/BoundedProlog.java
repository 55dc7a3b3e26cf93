package io.goalmanager.belief;

import alice.tuprolog.Engine;
import alice.tuprolog.ExecutionContext;
import alice.tuprolog.InvalidLibraryException;
import alice.tuprolog.Prolog;
import alice.tuprolog.Struct;

import java.lang.invoke.MethodHandles;
import java.lang.invoke.VarHandle;

/**
 * A tuProlog engine that stops a query when it runs past its bounds, built by
 * {@link PrologSandbox} with only the primitives a belief needs.
 *
 * <p>tuProlog's solver is a state machine that calls {@link Prolog#spy(String, Engine)} after every
 * state, on the solving thread; this engine uses that hook to count inferences, watch the clock,
 * and check the arguments of each goal before it is evaluated. Stopping uses tuProlog's own
 * {@link #solveHalt()}: the solver leaves at its next state with a failure, the engine stays
 * usable. Not thread-safe: one query at a time (the {@link EnginePool} sees to that).
 */
final class BoundedProlog extends Prolog {
    private static final long serialVersionUID = 1L;

    /** tuProlog's state names, as it passes them to the hook. */
    private static final String CALL = "Call";
    private static final String EVAL = "Eval";

    private static final VarHandle CONTEXT;
    private static final VarHandle GOAL;

    static {
        try {
            CONTEXT = MethodHandles.privateLookupIn(Engine.class, MethodHandles.lookup())
                    .findVarHandle(Engine.class, "currentContext", ExecutionContext.class);
            GOAL = MethodHandles.privateLookupIn(ExecutionContext.class, MethodHandles.lookup())
                    .findVarHandle(ExecutionContext.class, "currentGoal", Struct.class);
        } catch (ReflectiveOperationException e) {
            throw new ExceptionInInitializerError(e);
        }
    }

    /** The query being solved, or null (loading libraries, housekeeping solves). */
    private transient QueryRun run;

    BoundedProlog() throws InvalidLibraryException {
        super(new String[0]);
    }

    /** Starts watching {@code r}; the next solve is its query. */
    void begin(QueryRun r) {
        run = r;
    }

    /** Stops watching. */
    void end() {
        run = null;
    }

    /** The query being solved (the query library's primitives run only inside one). */
    QueryRun run() {
        QueryRun r = run;
        if (r == null) {
            throw new IllegalStateException("no query is running");
        }
        return r;
    }

    /** A withheld builtin was called by the running query. */
    void refused(String indicator) {
        QueryRun r = run;
        if (r != null) {
            r.refused(indicator);
        }
    }

    /** tuProlog reports a Prolog error (to a listener, not to the caller of solve). */
    void prologError(String message) {
        QueryRun r = run;
        if (r != null && message != null) {
            r.prologError(message.length() > 500 ? message.substring(0, 500) + "..." : message);
        }
    }

    @Override
    protected void spy(String state, Engine e) {
        QueryRun r = run;
        if (r == null || r.isStopped()) {
            return;
        }
        boolean stop = r.step();
        if (!stop && EVAL.equals(state)) {
            stop = r.inference();
        } else if (!stop && CALL.equals(state)) {
            ExecutionContext ctx = (ExecutionContext) CONTEXT.get(e);
            Struct goal = ctx == null ? null : (Struct) GOAL.get(ctx);
            stop = goal != null && r.checkGoal(goal);
        }
        if (stop) {
            solveHalt();
        }
    }
}
