package io.goalmanager.belief;

import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.locks.Lock;

/**
 * The knowledge base the StateMachine keeps the world in: ground facts plus Prolog rules.
 *
 * <p>Implementations are thread-safe. Semantic types of symbols are ignored ({@code cup:physobj}
 * and {@code cup} are the same constant); a nullary predicate {@code p()} is the Prolog atom
 * {@code p}.
 */
public interface Belief extends AutoCloseable {

    /** Adds a fact. A ground fact already present is not added twice. Returns true when the belief changed. */
    boolean assertFact(Term fact);

    /**
     * Removes a fact. With variables, every ground fact that unifies is removed (like
     * {@code retractall}). Returns true when the belief changed.
     */
    boolean retractFact(Term fact);

    /**
     * Removes every fact that is an instance of {@code pattern} (a ground pattern: that fact) and
     * returns the facts removed, so that callers can record exactly what went. The default
     * implementation is not atomic; implementations should override it.
     */
    default List<Term> retractMatching(Term pattern) {
        List<Term> gone = new java.util.ArrayList<>();
        for (Term f : facts()) {
            if (io.goalmanager.fol.Unifier.isInstanceOf(f, pattern.untyped()) && retractFact(f)) {
                gone.add(f);
            }
        }
        return gone;
    }

    /**
     * Every solution of {@code query} by Prolog resolution over facts and rules. Each map binds the
     * query's variables (keys are the query's own {@link Variable} objects). An empty list means the
     * query does not hold; a ground query that holds gives one empty map. {@code not(p)} is negation
     * as failure.
     */
    List<Map<Variable, Symbol>> query(Term query);

    /** True when {@code query} has at least one solution. */
    boolean holds(Term query);

    /** Loads Prolog facts and rules from a {@code .pl} file. */
    void loadProlog(Path file) throws IOException;

    /** Loads Prolog facts and rules from text; {@code sourceName} appears in error messages. */
    void loadTheory(String prologText, String sourceName);

    /** An independent copy: changes to either never reach the other. */
    Belief copy();

    /** A snapshot of the ground facts currently held. */
    Set<Term> facts();

    /** The number of ground facts. */
    int size();

    /**
     * The lock this belief's changes take, lent to a caller that must make a change and its own
     * record of it one step (the state machine's history): while the caller holds it, the belief's
     * changes re-enter it. Null (the default) when the belief has none to lend; the caller then
     * keeps a lock of its own around the belief's.
     */
    default Lock changeLock() {
        return null;
    }

    /** Releases resources; the belief must not be used afterwards. */
    @Override
    void close();
}
