package io.goalmanager.belief;

import alice.tuprolog.OperatorManager;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.locks.ReentrantLock;
import java.util.concurrent.locks.ReentrantReadWriteLock;

/**
 * The belief of the Goal Manager: ground facts in an indexed Java store, rules in an embedded
 * tuProlog engine, the two joined so that Prolog rules see the store's facts.
 *
 * <h2>Where things live</h2>
 * <ul>
 *   <li>Ground facts (asserted, or read from {@code .pl} text) live in a {@link FactStore}, indexed
 *       by functor and by the value of every argument: assert and retract are O(1), a query reads
 *       the smallest bucket among its bound arguments.</li>
 *   <li>Rules and non-ground facts live in a {@link RuleBase} and in the tuProlog engine.</li>
 *   <li>A query whose functor has no Prolog clauses and is not a Prolog builtin is answered from
 *       the store without touching Prolog; so is {@code not(p)} for such a {@code p} (negation as
 *       failure). Any other query is solved by tuProlog, where a bridge clause per store functor
 *       hands the store's facts to the rules ({@link StoreBridge}). A functor's store facts come
 *       before the solutions of its rules.</li>
 *   <li>The engine is created on the first query that needs it (a belief without rules may never
 *       start one), so creating and copying beliefs is cheap.</li>
 * </ul>
 *
 * <h2>Threads</h2>
 * A read-write lock: queries, {@link #facts()}, {@link #size()} and {@link #copy()} share it, and
 * store-only queries run in parallel; changes take it exclusively. tuProlog is not thread-safe, so
 * queries that need it are serialised by a second lock.
 *
 * <h2>Limits</h2>
 * Store facts whose functor a Prolog library already defines ({@code member/2}, {@code count/2},
 * ...) are answered from the store but are not visible to rules. Queries must not change the Prolog
 * database ({@code assert/1}, {@code retract/1}, ...): use {@link #assertFact} and
 * {@link #retractFact}. A query with more than {@link #DEFAULT_SOLUTION_LIMIT} solutions fails
 * with a {@link BeliefException}.
 */
public class PrologBelief implements Belief {
    /** Default maximum number of solutions of one Prolog query (guards against endless streams). */
    public static final int DEFAULT_SOLUTION_LIMIT = 1_000_000;

    private final ReentrantReadWriteLock lock = new ReentrantReadWriteLock();
    /** Serialises use of the engine (taken after {@link #lock}, never before). */
    private final ReentrantLock engineLock = new ReentrantLock();
    private final FactStore store;
    private final RuleBase rules;
    /** The operator table Prolog text is read with, once op/3 directives extended it (null: the standard one). */
    private OperatorManager ops;
    /** Created on first need; guarded by engineLock. */
    private PrologEngine engine;
    /** True when clauses were removed from the program and the engine must be reloaded. */
    private boolean engineStale;
    private final int solutionLimit;
    private volatile boolean closed;

    /** An empty belief. */
    public PrologBelief() {
        this(DEFAULT_SOLUTION_LIMIT);
    }

    /** An empty belief whose Prolog queries may have at most {@code solutionLimit} solutions. */
    public PrologBelief(int solutionLimit) {
        this(new FactStore(), new RuleBase(), null, solutionLimit);
    }

    private PrologBelief(FactStore store, RuleBase rules, OperatorManager ops, int solutionLimit) {
        if (solutionLimit < 1) {
            throw new IllegalArgumentException("solutionLimit must be positive: " + solutionLimit);
        }
        this.store = store;
        this.rules = rules;
        this.ops = ops;
        this.solutionLimit = solutionLimit;
    }

    // ------------------------------------------------------------------ changes

    /**
     * Adds a fact. A ground fact goes to the fact store; a fact with variables is a universally
     * quantified Prolog clause ({@code likes(?x,?x)}: everyone likes themself). Semantic types are
     * dropped. Returns true when the belief changed.
     */
    @Override
    public boolean assertFact(Term fact) {
        Term f = checkFact(fact);
        if (f.isGround()) {
            lock.writeLock().lock();
            try {
                ensureOpen();
                Functor functor = Functor.of(f);
                boolean newFunctor = !store.hasFunctor(functor);
                boolean added = store.add(f);
                if (added && newFunctor) {
                    bridgeIfEngine(functor);
                }
                return added;
            } finally {
                lock.writeLock().unlock();
            }
        }
        Term clause = Terms.canonicalVariables(f);
        lock.writeLock().lock();
        try {
            ensureOpen();
            if (!rules.add(clause)) {
                return false;
            }
            engineLock.lock();
            try {
                if (engine != null && !engineStale) {
                    engine.addClause(clause);
                }
            } finally {
                engineLock.unlock();
            }
            return true;
        } finally {
            lock.writeLock().unlock();
        }
    }

    /**
     * Removes a fact. With variables, every fact that is an instance of the pattern goes: ground
     * facts, and facts with variables asserted before (rules are never removed). Returns true when
     * the belief changed.
     */
    @Override
    public boolean retractFact(Term fact) {
        return !retractMatching(fact).isEmpty();
    }

    /**
     * Like {@link #retractFact} but says what was removed: the facts in canonical form, in the
     * order they were held (ground facts first).
     */
    @Override
    public List<Term> retractMatching(Term pattern) {
        Term p = checkFact(pattern);
        lock.writeLock().lock();
        try {
            ensureOpen();
            if (p.isGround()) {
                List<Term> gone = new ArrayList<>(1);
                if (store.remove(p)) {
                    gone.add(p);
                }
                return gone;
            }
            Pattern compiled = new Pattern(p);
            List<Term> gone = store.removeMatching(compiled);
            List<Term> clauses = rules.removeFactsMatching(compiled);
            if (!clauses.isEmpty()) {
                gone.addAll(clauses);
                engineLock.lock();
                try {
                    engineStale = true;
                } finally {
                    engineLock.unlock();
                }
            }
            return gone;
        } finally {
            lock.writeLock().unlock();
        }
    }

    @Override
    public void loadProlog(Path file) throws IOException {
        loadTheory(Files.readString(file, StandardCharsets.UTF_8), file.toString());
    }

    /**
     * Loads Prolog text: ground facts go to the fact store, rules and non-ground facts to Prolog,
     * {@code op/3} directives extend the operator table, other directives run once afterwards.
     * The whole text is read first: a syntax error throws a {@link BeliefException} saying
     * {@code sourceName:line:column} and loads nothing.
     */
    @Override
    public void loadTheory(String prologText, String sourceName) {
        OperatorManager readWith;
        lock.readLock().lock();
        try {
            ensureOpen();
            readWith = ops == null ? Builtins.defaultOperators() : (OperatorManager) ops.clone();
        } finally {
            lock.readLock().unlock();
        }
        // parsing is the slow part: done outside the lock
        TheoryParser.Parsed parsed = TheoryParser.parse(prologText, sourceName, readWith);
        lock.writeLock().lock();
        try {
            ensureOpen();
            if (!parsed.ops.isEmpty()) {
                OperatorManager next = ops == null ? Builtins.defaultOperators() : (OperatorManager) ops.clone();
                for (TheoryParser.OpDecl d : parsed.ops) {
                    next.opNew(d.name(), d.type(), d.priority());
                }
                ops = next;
            }
            for (Term f : parsed.facts) {
                Functor functor = Functor.of(f);
                boolean newFunctor = !store.hasFunctor(functor);
                if (store.add(f) && newFunctor) {
                    bridgeIfEngine(functor);
                }
            }
            engineLock.lock();
            try {
                for (Term c : parsed.clauses) {
                    if (rules.add(c) && engine != null && !engineStale) {
                        engine.addClause(c);
                    }
                }
            } finally {
                engineLock.unlock();
            }
        } finally {
            lock.writeLock().unlock();
        }
        for (TheoryParser.Directive d : parsed.directives) {
            try {
                if (!holds(d.goal())) {
                    throw new BeliefException(sourceName + ":" + d.line() + ": directive " + d.goal() + " failed");
                }
            } catch (BeliefException e) {
                if (e.getMessage().startsWith(sourceName + ":")) {
                    throw e;
                }
                throw new BeliefException(sourceName + ":" + d.line() + ": directive " + d.goal() + ": "
                        + e.getMessage(), e);
            }
        }
    }

    // ------------------------------------------------------------------ queries

    @Override
    public List<Map<Variable, Symbol>> query(Term query) {
        return ask(query, Integer.MAX_VALUE);
    }

    @Override
    public boolean holds(Term query) {
        if (query.isGround()) {
            // the most frequent question (a ground condition): no variables to collect or bind
            Term q = Terms.normalize(query);
            lock.readLock().lock();
            try {
                ensureOpen();
                if (storeAnswers(q)) {
                    return storeHolds(q);
                }
            } finally {
                lock.readLock().unlock();
            }
        }
        return !ask(query, 1).isEmpty();
    }

    private List<Map<Variable, Symbol>> ask(Term query, int max) {
        Term q = Terms.normalize(query);
        List<Variable> keys = Terms.queryVariables(query);
        lock.readLock().lock();
        try {
            ensureOpen();
            Term negated = negated(q);
            if (negated != null && storeAnswers(negated)) {
                List<Map<Variable, Symbol>> out = new ArrayList<>(1);
                if (!storeHolds(negated)) {
                    out.add(new HashMap<>(2));
                }
                return out;
            }
            if (negated == null && storeAnswers(q)) {
                Pattern p = new Pattern(q);
                int[] slots = new int[keys.size()];
                for (int i = 0; i < slots.length; i++) {
                    slots[i] = p.slotOf((Variable) keys.get(i).untyped());
                }
                return store.solutions(p, keys, slots, max);
            }
            return solveWithProlog(q, keys, max);
        } finally {
            lock.readLock().unlock();
        }
    }

    private List<Map<Variable, Symbol>> solveWithProlog(Term q, List<Variable> keys, int max) {
        refuseDatabaseChanges(q);
        List<Variable> vars = new ArrayList<>(keys.size());
        for (Variable k : keys) {
            vars.add((Variable) k.untyped());
        }
        engineLock.lock();
        try {
            return engine().solve(q, keys, vars, max, solutionLimit);
        } catch (StackOverflowError e) {
            // deep or endless recursion: the engine's state is unknown now, start afresh next time
            engine = null;
            throw new BeliefException("query " + q + ": Prolog recursion too deep", e);
        } catch (RuntimeException e) {
            if (e instanceof BeliefException) {
                throw e;
            }
            engine = null;
            throw new BeliefException("query " + q + ": " + e, e);
        } finally {
            engineLock.unlock();
        }
    }

    /** The engine, created or reloaded when needed. Caller holds engineLock and a belief lock. */
    private PrologEngine engine() {
        if (engine == null) {
            PrologEngine e = new PrologEngine(store);
            e.load(store.functors(), rules.clauses());
            engine = e;
            engineStale = false;
        } else if (engineStale) {
            engine.reload(store.functors(), rules.clauses());
            engineStale = false;
        }
        return engine;
    }

    /** After a new store functor appears: give the engine, if there is one, its bridge clause. */
    private void bridgeIfEngine(Functor f) {
        engineLock.lock();
        try {
            if (engine != null && !engineStale) {
                engine.bridge(f);
            }
        } finally {
            engineLock.unlock();
        }
    }

    /** The predicate {@code p} of {@code not(p)} / {@code ~p}, or null when {@code q} is no negation. */
    private static Term negated(Term q) {
        if (!q.isNegation()) {
            return null;
        }
        Symbol inner = q.get(0);
        if (inner instanceof Term) {
            return (Term) inner;
        }
        if (inner.isVariable() || inner.isNumber()) {
            return null;
        }
        return new Predicate(inner.getName());
    }

    /** True when the store alone decides {@code q} (nested negations included). */
    private boolean storeAnswers(Term q) {
        Term inner = negated(q);
        if (inner != null) {
            return storeAnswers(inner);
        }
        if (q.isNegation()) {
            return false;
        }
        Functor f = Functor.of(q);
        return !rules.defines(f) && (store.hasFunctor(f) || !Builtins.isBuiltin(f));
    }

    private boolean storeHolds(Term q) {
        Term inner = negated(q);
        if (inner != null) {
            return !storeHolds(inner);
        }
        return store.holds(new Pattern(q));
    }

    private static void refuseDatabaseChanges(Symbol s) {
        if (s instanceof Term) {
            Term t = (Term) s;
            if (Builtins.changesDatabase(new Functor(t.getName(), t.size()))) {
                throw new BeliefException("a query must not change the belief: " + t.getName() + "/" + t.size()
                        + " (use assertFact / retractFact)");
            }
            for (Symbol a : t.getArgs()) {
                refuseDatabaseChanges(a);
            }
        }
    }

    // ------------------------------------------------------------------ the rest

    /**
     * An independent copy: facts, rules and operators; no engine until the copy needs one. Facts
     * are shared copy-on-write per functor, so a copy costs O(functors), not O(facts).
     */
    @Override
    public PrologBelief copy() {
        lock.readLock().lock();
        try {
            ensureOpen();
            return new PrologBelief(store.copy(), rules.copy(),
                    ops == null ? null : (OperatorManager) ops.clone(), solutionLimit);
        } finally {
            lock.readLock().unlock();
        }
    }

    /** The ground facts, functor by functor in order of first assertion (canonical form). */
    @Override
    public Set<Term> facts() {
        lock.readLock().lock();
        try {
            ensureOpen();
            return store.snapshot();
        } finally {
            lock.readLock().unlock();
        }
    }

    @Override
    public int size() {
        lock.readLock().lock();
        try {
            ensureOpen();
            return store.size();
        } finally {
            lock.readLock().unlock();
        }
    }

    /** The rules and non-ground facts held for Prolog, in load order (canonical variable names). */
    public List<Term> rules() {
        lock.readLock().lock();
        try {
            ensureOpen();
            return new ArrayList<>(rules.clauses());
        } finally {
            lock.readLock().unlock();
        }
    }

    /** Releases the engine and lets copies that share facts with this belief change them in place. */
    @Override
    public void close() {
        lock.writeLock().lock();
        try {
            if (closed) {
                return;
            }
            closed = true;
            store.release();
            engineLock.lock();
            try {
                engine = null;
            } finally {
                engineLock.unlock();
            }
        } finally {
            lock.writeLock().unlock();
        }
    }

    private void ensureOpen() {
        if (closed) {
            throw new IllegalStateException("belief is closed");
        }
    }

    /** Canonical form of a fact or pattern, refusing what cannot be one. */
    private static Term checkFact(Term fact) {
        if (fact == null) {
            throw new IllegalArgumentException("fact is null");
        }
        Functor f = Functor.of(fact);
        if (fact.isNegation() || Builtins.isPrimitive(f)) {
            throw new BeliefException("not a fact: " + fact);
        }
        return Terms.normalize(fact);
    }
}
