package io.goalmanager.state;

import io.goalmanager.belief.Belief;
import io.goalmanager.belief.PrologBelief;
import io.goalmanager.fol.Fol;
import io.goalmanager.fol.Predicate;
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
import java.util.concurrent.locks.Lock;
import java.util.concurrent.locks.ReentrantLock;

import org.apache.logging.log4j.LogManager;
import org.apache.logging.log4j.Logger;

/**
 * The state of the world as the Goal Manager believes it: a {@link Belief} (facts and Prolog
 * rules), a bounded history of changes with their causes, and listeners told of every change.
 *
 * <p>Thread-safe. A change of the belief and its history entry happen together under one lock, so
 * the history's order is the order the belief changed in, and {@link #copy()} sees a belief and a
 * history that match. That lock is the belief's own write lock when the belief lends it
 * ({@link Belief#changeLock()}): one lock per effect, not one around the other. Listeners are called after the change, outside that lock, on the changing
 * thread (so they may query or change the state); with several changing threads they may be called
 * out of sequence order, which {@link StateChange#getSequence()} restores. A listener that throws
 * is logged and does not stop the others.
 *
 * <p>{@link #copy()} gives an independent clone used to simulate goals without acting. Effects are
 * applied with {@link #applyEffect}: {@code not(p)} retracts {@code p}, anything else is asserted.
 */
public class StateMachine implements AutoCloseable {
    private static final Logger LOG = LogManager.getLogger(StateMachine.class);

    /** Default number of changes the history keeps (the oldest are dropped first). */
    public static final int DEFAULT_HISTORY_LIMIT = 100_000;

    private final Belief belief;
    private final int historyLimit;
    private final ArrayDeque<StateChange> history = new ArrayDeque<>();
    private final CopyOnWriteArrayList<StateListener> listeners = new CopyOnWriteArrayList<>();
    /**
     * Guards history and sequence, and makes "change the belief, record it" one step: the
     * belief's write lock when it lends it, so that an effect takes one lock, not two nested
     * (two goal threads' effects and questions then wait for one lock, never for a holder of the
     * other that waits in turn).
     */
    private final Lock changeLock;
    private long sequence;
    /**
     * For a copy: the state machine it was copied from, whose changes up to {@link #inheritedUntil}
     * begin this one's history. They are read from there, not copied: a copy costs no history, so
     * that a thousand simulated goals kept after their end do not keep a thousand copies of it
     * (measured: 419 KB each with a full history of 100,000 changes).
     */
    private final StateMachine parent;
    private final long inheritedUntil;

    /** A state machine over a fresh embedded Prolog belief. */
    public StateMachine() {
        this(new PrologBelief(), DEFAULT_HISTORY_LIMIT);
    }

    /** A state machine over {@code belief} (not copied) with the default history limit. */
    public StateMachine(Belief belief) {
        this(belief, DEFAULT_HISTORY_LIMIT);
    }

    /** A state machine over {@code belief} keeping at most {@code historyLimit} changes (0: none). */
    public StateMachine(Belief belief, int historyLimit) {
        this(belief, historyLimit, null, 0);
    }

    private StateMachine(Belief belief, int historyLimit, StateMachine parent, long inheritedUntil) {
        this.belief = belief;
        this.historyLimit = Math.max(0, historyLimit);
        Lock lent = belief.changeLock();
        this.changeLock = lent != null ? lent : new ReentrantLock();
        this.parent = parent;
        this.inheritedUntil = inheritedUntil;
        this.sequence = inheritedUntil;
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

    /** Asserts a fact; when the belief changed, records it (history entry, listeners) with its cause. */
    public boolean assertFact(Term fact, ChangeCause cause) {
        StateChange change = null;
        changeLock.lock();
        try {
            if (belief.assertFact(fact)) {
                change = record(StateChange.Kind.ASSERT, fact, cause);
            }
        } finally {
            changeLock.unlock();
        }
        notifyListeners(change);
        return change != null;
    }

    /**
     * Retracts a fact; with variables every matching fact goes and each one removed gets its own
     * history entry (the fact as it was held). Returns true when the belief changed.
     */
    public boolean retractFact(Term fact, ChangeCause cause) {
        List<StateChange> changes = new ArrayList<>(1);
        changeLock.lock();
        try {
            if (fact.isGround()) {
                if (belief.retractFact(fact)) {
                    changes.add(record(StateChange.Kind.RETRACT, fact, cause));
                }
            } else {
                for (Term gone : belief.retractMatching(fact)) {
                    changes.add(record(StateChange.Kind.RETRACT, gone, cause));
                }
            }
        } finally {
            changeLock.unlock();
        }
        for (StateChange c : changes) {
            notifyListeners(c);
        }
        return !changes.isEmpty();
    }

    /**
     * Applies an effect: {@code not(p)} (or {@code ~p}) retracts {@code p}, any other term is
     * asserted. {@code not(raining)} (a bare name inside) retracts the nullary {@code raining}.
     */
    public boolean applyEffect(Term effect, ChangeCause cause) {
        if (effect.isNegation()) {
            Symbol inner = effect.get(0);
            if (inner instanceof Term) {
                return retractFact((Term) inner, cause);
            }
            if (!inner.isVariable() && !inner.isNumber()) {
                return retractFact(new Predicate(inner.getName()), cause);
            }
            throw new IllegalArgumentException("cannot apply effect " + effect);
        }
        return assertFact(effect, cause);
    }

    /** True when the query has a solution (facts and rules; {@code not(p)} by negation as failure). */
    public boolean holds(String query) {
        return belief.holds(asTerm(query));
    }

    /** True when the query has a solution. */
    public boolean holds(Term query) {
        return belief.holds(query);
    }

    /** Every solution of the query, as bindings of its variables. */
    public List<Map<Variable, Symbol>> query(String query) {
        return belief.query(asTerm(query));
    }

    /** Every solution of the query, keyed by the query's own variables. */
    public List<Map<Variable, Symbol>> query(Term query) {
        return belief.query(query);
    }

    /** Loads the facts and rules of a Prolog file. */
    public void loadProlog(Path file) {
        try {
            belief.loadProlog(file);
        } catch (IOException e) {
            String why = e instanceof java.nio.file.NoSuchFileException ? "no such file" : e.getMessage();
            throw new UncheckedIOException("cannot read " + file + ": " + why, e);
        }
    }

    /**
     * An independent clone: the same facts, rules and history, no listeners. Changes to the copy
     * never reach this state machine (simulated goals run on a clone: {@code docs/semantics.md#simulation}).
     * The copy's history begins with this one's changes up to the copy, as long as this one keeps
     * them (they are read from here, not copied), followed by the copy's own.
     */
    public StateMachine copy() {
        changeLock.lock();
        try {
            return new StateMachine(belief.copy(), historyLimit, this, sequence);
        } finally {
            changeLock.unlock();
        }
    }

    /** The maximum number of changes the history keeps (0: none). */
    public int getHistoryLimit() {
        return historyLimit;
    }

    /** The recorded changes, oldest first (a snapshot). */
    public List<StateChange> getHistory() {
        List<StateChange> out = new ArrayList<>();
        collect(Long.MAX_VALUE, out);
        // a copy's inherited changes and its own together keep the limit, the newest kept
        return out.size() > historyLimit ? new ArrayList<>(out.subList(out.size() - historyLimit, out.size())) : out;
    }

    /** The changes caused by one goal, oldest first. */
    public List<StateChange> getHistory(long goalId) {
        List<StateChange> out = new ArrayList<>();
        for (StateChange c : getHistory()) {
            if (c.getCause().getGoalId() == goalId) {
                out.add(c);
            }
        }
        return out;
    }

    /** Adds the changes numbered up to {@code until} to {@code out}, inherited ones first, oldest first. */
    private void collect(long until, List<StateChange> out) {
        if (parent != null) {
            parent.collect(Math.min(until, inheritedUntil), out); // not under this one's lock: no lock order to keep
        }
        changeLock.lock();
        try {
            for (StateChange c : history) {
                if (c.getSequence() > until) {
                    break;
                }
                out.add(c);
            }
        } finally {
            changeLock.unlock();
        }
    }

    /** Adds a listener told of every later change. */
    public void addListener(StateListener listener) {
        listeners.add(listener);
    }

    /** Removes a listener. */
    public void removeListener(StateListener listener) {
        listeners.remove(listener);
    }

    /** Numbers and keeps a change. Caller holds changeLock. */
    private StateChange record(StateChange.Kind kind, Term fact, ChangeCause cause) {
        StateChange change = new StateChange(++sequence, System.currentTimeMillis(), kind, fact,
                cause == null ? ChangeCause.EXTERNAL : cause);
        if (historyLimit > 0) {
            if (history.size() >= historyLimit) {
                history.removeFirst();
            }
            history.addLast(change);
        }
        return change;
    }

    private void notifyListeners(StateChange change) {
        if (change == null) {
            return;
        }
        for (StateListener l : listeners) {
            try {
                l.stateChanged(change);
            } catch (RuntimeException e) {
                LOG.warn("state listener {} failed on {}: {}", l, change, e.toString(), e);
            }
        }
    }

    private static Term asTerm(String text) {
        return Fol.parsePredicate(text);
    }

    /** Drops the listeners and closes the belief. */
    @Override
    public void close() {
        listeners.clear();
        belief.close();
    }
}
