package io.goalmanager.belief;

import alice.tuprolog.Library;
import alice.tuprolog.Struct;
import io.goalmanager.fol.Term;

import java.util.List;

/**
 * The tuProlog library through which Prolog rules reach the facts of the belief's {@link FactStore}.
 *
 * <p>Its one primitive {@code '$gm_facts'(Goal, List)} unifies {@code List} with the store facts
 * matching {@code Goal}, read through the store's argument indexes. For every functor with store
 * facts, the engine holds one clause
 * {@code f(A1..An) :- '$gm_facts'(f(A1..An), L), '$gm_in'(f(A1..An), L).}, so a rule calling
 * {@code f} sees those facts as if they were clauses. (tuProlog primitives are deterministic, hence
 * the list, walked by {@code '$gm_in'/2} for backtracking.)
 *
 * <p>Public only because tuProlog calls primitives by reflection; not part of the project's API.
 * One instance per engine; before each query the engine points it at a snapshot of its belief's
 * store, so that the query reads facts without holding the belief's lock and writers never wait
 * for a query.
 */
public final class StoreBridge extends Library {
    private static final long serialVersionUID = 1L;

    /** The name of the primitive, as Prolog sees it. */
    static final String PRIMITIVE = "$gm_facts";
    /** The list walker the bridge clauses use instead of member/2. */
    static final String MEMBER = "$gm_in";

    /** The facts of the running query: a copy-on-write snapshot of the belief's store. */
    private transient FactStore store;

    StoreBridge() {
        this.store = new FactStore();
    }

    /** The facts the next query sees (set by the engine's thread before each query). */
    void setStore(FactStore facts) {
        this.store = facts;
    }

    /**
     * The list walker of the bridge clauses: like {@code member/2} without its type guard, and
     * without a choice point for the common one-fact answer (a bound first argument).
     */
    @Override
    public String getTheory() {
        return "'" + MEMBER + "'(X, [Y]) :- !, X = Y.\n"
                + "'" + MEMBER + "'(X, [X|_]).\n"
                + "'" + MEMBER + "'(X, [_|T]) :- '" + MEMBER + "'(X, T).\n";
    }

    /**
     * {@code '$gm_facts'(Goal, List)}: the store facts that are instances of {@code Goal}, in store
     * order. Runs inside a Prolog query, on the query's thread, reading the query's snapshot.
     *
     * @param goal the goal pattern (a callable term)
     * @param list unified with the list of matching facts
     * @return whether the unification succeeded
     */
    public boolean $gm_facts_2(alice.tuprolog.Term goal, alice.tuprolog.Term list) {
        alice.tuprolog.Term g = goal.getTerm();
        if (!(g instanceof Struct)) {
            return false;
        }
        Term pattern = PrologTerms.fromPrologTop(g);
        List<Term> facts = store.matching(new Pattern(pattern));
        Struct l = new Struct();
        for (int i = facts.size() - 1; i >= 0; i--) {
            l = new Struct(PrologTerms.toProlog(facts.get(i)), l);
        }
        return unify(list, l);
    }
}
