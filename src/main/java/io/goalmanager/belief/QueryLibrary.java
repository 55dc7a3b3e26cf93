package io.goalmanager.belief;

import alice.tuprolog.BuiltIn;
import alice.tuprolog.Library;
import alice.tuprolog.PrologError;
import alice.tuprolog.Struct;

/**
 * How a belief query runs inside tuProlog: the engine is asked the variable-free goal
 * {@code '$gm_run'}; that primitive pushes the caller's goal followed by {@code '$gm_answer'},
 * which reads each solution's bindings into Java (within the query's size bounds) and fails to
 * ask for the next one, or succeeds once enough are read.
 *
 * <p>Why not solve the goal directly: when tuProlog ends a query it copies the whole goal with its
 * bindings (on failure and on a forced stop too), and a binding built to share subterms
 * ({@code X = f(A,A), A = f(B,B), ...}) expands exponentially in that copy. A goal without
 * variables has nothing to copy; the answers are read here, with a node budget.
 *
 * <p>Public only because tuProlog calls primitives by reflection; not part of the project's API.
 */
public final class QueryLibrary extends Library {
    private static final long serialVersionUID = 1L;

    /** The goal a query is solved as. */
    static final String RUN = "$gm_run";
    static final String ANSWER = "$gm_answer";

    private final transient BoundedProlog prolog;
    /** Used for its {@code '$call'/1}: pushing a goal onto the running query, as {@code call/1} does. */
    private final transient BuiltIn caller;

    QueryLibrary(BoundedProlog prolog) {
        this.prolog = prolog;
        this.caller = new BuiltIn(prolog);
    }

    /**
     * {@code '$gm_run'}: pushes the running query's goal, then {@code '$gm_answer'}.
     *
     * @return true
     * @throws PrologError when the goal is not callable
     */
    public boolean $gm_run_0() throws PrologError {
        QueryRun run = prolog.run();
        return caller.$call_1(new Struct(",", run.goal(), new Struct(ANSWER)));
    }

    /**
     * {@code '$gm_answer'}: records the bindings of this solution.
     *
     * @return true when no more solutions are wanted (enough, or a bound was hit), false to
     *     backtrack into the goal for the next one
     */
    public boolean $gm_answer_0() {
        return prolog.run().answer();
    }
}
