package io.goalmanager.belief;

import alice.tuprolog.InvalidLibraryException;
import alice.tuprolog.NoMoreSolutionException;
import alice.tuprolog.NoSolutionException;
import alice.tuprolog.Prolog;
import alice.tuprolog.SolveInfo;
import alice.tuprolog.Struct;
import alice.tuprolog.Var;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;
import org.apache.logging.log4j.LogManager;
import org.apache.logging.log4j.Logger;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * One tuProlog engine of one belief: the rules and non-ground facts, a bridge clause per store
 * functor, and the {@link StoreBridge} library. Not thread-safe (neither is tuProlog):
 * {@link PrologBelief} serialises every use.
 */
final class PrologEngine {
    private static final Logger LOG = LogManager.getLogger(PrologEngine.class);

    private final Prolog prolog;
    private final Set<Functor> bridged = new HashSet<>();
    /** The message of the last uncaught Prolog error (tuProlog reports it to a listener, not the caller). */
    private String lastError;

    PrologEngine(FactStore store) {
        try {
            prolog = new Prolog(Builtins.LIBRARIES);
            prolog.loadLibrary(new StoreBridge(store));
        } catch (InvalidLibraryException e) {
            throw new BeliefException("cannot start the Prolog engine: " + e.getMessage(), e);
        }
        prolog.addWarningListener(e -> LOG.debug("prolog: {}", e.getMsg()));
        prolog.addExceptionListener(e -> lastError = e.getMsg());
    }

    /** Loads the bridges of the store's functors and the program (onto an empty theory). */
    void load(Iterable<Functor> storeFunctors, Iterable<Term> clauses) {
        for (Functor f : storeFunctors) {
            bridge(f);
        }
        for (Term c : clauses) {
            addClause(c);
        }
    }

    /** Empties the theory and loads it again: how clauses are removed (rare: non-ground facts only). */
    void reload(Iterable<Functor> storeFunctors, Iterable<Term> clauses) {
        prolog.clearTheory();
        bridged.clear();
        load(storeFunctors, clauses);
    }

    /**
     * Makes the store's facts of {@code f} visible to Prolog rules. A functor the libraries define
     * ({@code member/2}, ...) gets no bridge: a clause would override the library predicate.
     */
    void bridge(Functor f) {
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
    void addClause(Term clause) {
        Struct s = (Struct) PrologTerms.toProlog(clause, new HashMap<>());
        prolog.getTheoryManager().assertZ(s, true, null, false);
    }

    /**
     * Solves a query (canonical FOL) and converts the solutions: {@code keys.get(i)} is bound to
     * the value of the query variable {@code vars.get(i)}; unbound variables are left out.
     *
     * @param max stop after this many solutions (1 for holds)
     * @param limit more solutions than this is an error (an endless stream, e.g. {@code repeat})
     */
    List<Map<Variable, Symbol>> solve(Term query, List<Variable> keys, List<Variable> vars, int max, int limit) {
        Map<Variable, Var> pv = new HashMap<>();
        alice.tuprolog.Term goal = PrologTerms.toProlog(query, pv);
        String[] names = new String[vars.size()];
        for (int i = 0; i < names.length; i++) {
            Var v = pv.get(vars.get(i));
            names[i] = v == null ? null : v.getName();
        }
        List<Map<Variable, Symbol>> out = new ArrayList<>();
        lastError = null;
        try {
            SolveInfo info = prolog.solve(goal);
            while (true) {
                if (info.isHalted()) {
                    throw new BeliefException("Prolog error in query " + query
                            + (lastError == null ? "" : ": " + lastError));
                }
                if (!info.isSuccess()) {
                    break;
                }
                Map<Variable, Symbol> m = new HashMap<>(keys.size() * 2);
                Map<Var, Variable> back = new IdentityHashMap<>();
                for (int i = 0; i < names.length; i++) {
                    if (names[i] == null) {
                        continue;
                    }
                    alice.tuprolog.Term value = info.getVarValue(names[i]);
                    if (value != null && !(value.getTerm() instanceof Var)) {
                        m.put(keys.get(i), PrologTerms.fromProlog(value, back));
                    }
                }
                out.add(m);
                if (out.size() >= max || !prolog.hasOpenAlternatives()) {
                    break;
                }
                if (out.size() >= limit) {
                    throw new BeliefException("query " + query + " has more than " + limit + " solutions");
                }
                info = prolog.solveNext();
            }
        } catch (NoSolutionException | NoMoreSolutionException e) {
            // no (more) solutions: what has been collected is the answer
        } finally {
            prolog.solveEnd();
        }
        return out;
    }
}
