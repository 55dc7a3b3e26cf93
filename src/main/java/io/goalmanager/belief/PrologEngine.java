package io.goalmanager.belief;

import alice.tuprolog.InvalidLibraryException;
import alice.tuprolog.SolveInfo;
import alice.tuprolog.Struct;
import alice.tuprolog.Var;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;

import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * One tuProlog engine of a belief, built by {@link PrologSandbox}: the rules and non-ground facts,
 * a bridge clause per store functor, the {@link StoreBridge} and {@link QueryLibrary}. Holds a
 * copy of the belief's program, brought up to date before each query ({@link #sync}); reads the
 * facts from a store snapshot. Not thread-safe (neither is tuProlog): one query at a time, which
 * the {@link EnginePool} guarantees.
 */
final class PrologEngine {
    /** Above this many inferences a query's leftovers are dropped at once instead of at the next query. */
    private static final long TIDY_AFTER = 100_000;

    /** The program an engine must hold: rules and non-ground facts in load order. */
    record Program(long epoch, List<Term> clauses) {
    }

    private final BoundedProlog prolog;
    private final StoreBridge bridge;
    private final Set<Functor> bridged = new HashSet<>();
    /** Which program this engine holds: its epoch and how many of its clauses are loaded. */
    private long epoch = -1;
    private int loaded;
    /** The store functor generation last bridged. */
    private long functorGeneration = -1;
    /** True once a query was stopped: the engine is not used again (see {@link #isSpent()}). */
    private boolean spent;

    PrologEngine() {
        try {
            prolog = new BoundedProlog();
            bridge = new StoreBridge();
            PrologSandbox.install(prolog, bridge, new QueryLibrary(prolog));
        } catch (InvalidLibraryException e) {
            throw new BeliefException("cannot start the Prolog engine: " + e.getMessage(), e);
        }
        prolog.setWarning(false);
        prolog.addExceptionListener(e -> prolog.prologError(e.getMsg()));
        // tuProlog keeps the state of its first query for ever: make it an empty one
        tidy();
    }

    /** Brings the engine's program and bridges up to date and points it at {@code facts}. */
    void sync(Program program, FactStore facts, long functors) {
        if (program.epoch() != epoch) {
            // clauses were removed: start from the libraries again
            prolog.clearTheory();
            bridged.clear();
            loaded = 0;
            functorGeneration = -1;
            epoch = program.epoch();
        }
        List<Term> clauses = program.clauses();
        for (int i = loaded; i < clauses.size(); i++) {
            addClause(clauses.get(i));
        }
        loaded = clauses.size();
        if (functors != functorGeneration) {
            for (Functor f : facts.functors()) {
                bridge(f);
            }
            functorGeneration = functors;
        }
        bridge.setStore(facts);
    }

    /**
     * Makes the store's facts of {@code f} visible to Prolog rules. A functor the engine defines
     * ({@code member/2}, ...) gets no bridge: a clause would override the library predicate.
     */
    private void bridge(Functor f) {
        if (!bridged.add(f) || Builtins.isBuiltin(f)) {
            return;
        }
        alice.tuprolog.Term head;
        if (f.arity() == 0) {
            head = new Struct(f.name());
        } else {
            alice.tuprolog.Term[] args = new alice.tuprolog.Term[f.arity()];
            for (int i = 0; i < args.length; i++) {
                args[i] = new Var("A" + i);
            }
            head = new Struct(f.name(), args);
        }
        Var list = new Var("L");
        Struct body = new Struct(",", new Struct(StoreBridge.PRIMITIVE, head, list), new Struct(StoreBridge.MEMBER, head, list));
        // first, so that a functor's store facts come before its rules' solutions whatever the load order
        prolog.getTheoryManager().assertA(new Struct(":-", head, body), true, null, false);
    }

    /** Adds a rule or non-ground fact (FOL form) at the end of the program. */
    private void addClause(Term clause) {
        Struct s = (Struct) PrologTerms.toProlog(clause, new HashMap<>());
        prolog.getTheoryManager().assertZ(s, true, null, false);
    }

    /**
     * Solves a query (canonical FOL) within {@code limits}: {@code keys.get(i)} is bound to the
     * value of the query variable {@code vars.get(i)}; unbound variables are left out.
     *
     * @param max      stop after this many solutions (1 for holds)
     * @param deadline {@link System#nanoTime()} by which the query must be done
     * @throws BeliefException when a bound is exceeded, a withheld builtin is called, or Prolog
     *     raises an error the query does not catch
     */
    List<Map<Variable, Symbol>> solve(Term query, List<Variable> keys, List<Variable> vars, int max,
            PrologLimits limits, long deadline) {
        Map<Variable, Var> pv = new HashMap<>();
        alice.tuprolog.Term goal = PrologTerms.toProlog(query, pv);
        Var[] template = new Var[vars.size()];
        for (int i = 0; i < template.length; i++) {
            template[i] = pv.get(vars.get(i));
        }
        QueryRun run = new QueryRun(query, goal, keys, template, max, limits, deadline);
        SolveInfo info;
        prolog.begin(run);
        try {
            info = prolog.solve(new Struct(QueryLibrary.RUN));
        } finally {
            prolog.end();
            prolog.solveEnd();
        }
        if (run.isStopped()) {
            spent = true;
        } else if (run.inferences() > TIDY_AFTER) {
            tidy();
        }
        return run.result(info.isHalted());
    }

    /**
     * True after a query was stopped at a bound. tuProlog leaves a stopped query's bindings in
     * the clause copies it was using (it undoes them only by backtracking), where they would keep
     * what the query built alive; such an engine is dropped and a fresh one made on demand.
     */
    boolean isSpent() {
        return spent;
    }

    /** A trivial query, so that the engine lets go of what the last one built. */
    private void tidy() {
        prolog.solve(new Struct("true"));
        prolog.solveEnd();
    }

    /** What this engine holds. */
    EngineInfo info() {
        return PrologSandbox.describe(prolog);
    }
}
