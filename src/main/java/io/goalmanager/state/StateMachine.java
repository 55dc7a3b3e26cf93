package io.goalmanager.state;

import io.goalmanager.belief.Belief;
import io.goalmanager.belief.PrologBelief;
import io.goalmanager.fol.Fol;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CopyOnWriteArrayList;

/**
 * The state of the world as the Goal Manager believes it: a {@link Belief} (facts and Prolog
 * rules), a bounded history of changes with their causes, and listeners told of every change.
 *
 * <p>Thread-safe. {@link #copy()} gives an independent clone used to simulate goals without acting.
 * Effects are applied with {@link #applyEffect}: {@code not(p)} retracts {@code p}, anything else
 * is asserted.
 */
public class StateMachine implements AutoCloseable {
    /** Default number of changes the history keeps (the oldest are dropped first). */
    public static final int DEFAULT_HISTORY_LIMIT = 100_000;

    private final Belief belief;
    private final int historyLimit;
    private final ArrayDeque<StateChange> history = new ArrayDeque<>();
    private final CopyOnWriteArrayList<StateListener> listeners = new CopyOnWriteArrayList<>();
    private long sequence;

    /** A state machine over a fresh embedded Prolog belief. */
    public StateMachine() {
        this(new PrologBelief(), DEFAULT_HISTORY_LIMIT);
    }

    public StateMachine(Belief belief) {
        this(belief, DEFAULT_HISTORY_LIMIT);
    }

    public StateMachine(Belief belief, int historyLimit) {
        this.belief = belief;
        this.historyLimit = Math.max(0, historyLimit);
    }

    /** The belief underneath (shared, not a copy). */
    public Belief getBelief() {
        return belief;
    }

    /** Asserts a fact given as text, e.g. {@code at(self,kitchen)}. */
    public boolean assertFact(String fact) {
        return assertFact(asTerm(fact), ChangeCause.EXTERNAL);
    }

    /** Retracts a fact given as text; with variables every matching fact goes. */
    public boolean retractFact(String fact) {
        return retractFact(asTerm(fact), ChangeCause.EXTERNAL);
    }

    public boolean assertFact(Term fact, ChangeCause cause) {
        boolean changed = belief.assertFact(fact);
        if (changed) {
            record(StateChange.Kind.ASSERT, fact, cause);
        }
        return changed;
    }

    public boolean retractFact(Term fact, ChangeCause cause) {
        boolean changed = belief.retractFact(fact);
        if (changed) {
            record(StateChange.Kind.RETRACT, fact, cause);
        }
        return changed;
    }

    /** Applies an effect: {@code not(p)} (or {@code ~p}) retracts {@code p}, any other term is asserted. */
    public boolean applyEffect(Term effect, ChangeCause cause) {
        if (effect.isNegation() && effect.get(0) instanceof Term) {
            return retractFact((Term) effect.get(0), cause);
        }
        return assertFact(effect, cause);
    }

    /** True when the query has a solution (facts and rules; {@code not(p)} by negation as failure). */
    public boolean holds(String query) {
        return belief.holds(asTerm(query));
    }

    public boolean holds(Term query) {
        return belief.holds(query);
    }

    /** Every solution of the query, as bindings of its variables. */
    public List<Map<Variable, Symbol>> query(String query) {
        return belief.query(asTerm(query));
    }

    public List<Map<Variable, Symbol>> query(Term query) {
        return belief.query(query);
    }

    /** Loads the facts and rules of a Prolog file. */
    public void loadProlog(Path file) {
        try {
            belief.loadProlog(file);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read " + file + ": " + e.getMessage(), e);
        }
    }

    /**
     * An independent clone: the same facts, rules and history, no listeners. Changes to the copy
     * never reach this state machine (seed 3.1.2: simulated goals run on a clone).
     */
    public StateMachine copy() {
        StateMachine c = new StateMachine(belief.copy(), historyLimit);
        synchronized (this) {
            c.history.addAll(history);
            c.sequence = sequence;
        }
        return c;
    }

    /** The recorded changes, oldest first (a snapshot). */
    public synchronized List<StateChange> getHistory() {
        return new ArrayList<>(history);
    }

    /** The changes caused by one goal, oldest first. */
    public synchronized List<StateChange> getHistory(long goalId) {
        List<StateChange> out = new ArrayList<>();
        for (StateChange c : history) {
            if (c.getCause().getGoalId() == goalId) {
                out.add(c);
            }
        }
        return out;
    }

    public void addListener(StateListener listener) {
        listeners.add(listener);
    }

    public void removeListener(StateListener listener) {
        listeners.remove(listener);
    }

    private void record(StateChange.Kind kind, Term fact, ChangeCause cause) {
        StateChange change;
        synchronized (this) {
            change = new StateChange(++sequence, System.currentTimeMillis(), kind, fact, cause);
            if (historyLimit > 0) {
                if (history.size() >= historyLimit) {
                    history.removeFirst();
                }
                history.addLast(change);
            }
        }
        for (StateListener l : listeners) {
            l.stateChanged(change);
        }
    }

    private static Term asTerm(String text) {
        return Fol.parsePredicate(text);
    }

    @Override
    public void close() {
        listeners.clear();
        belief.close();
    }
}
