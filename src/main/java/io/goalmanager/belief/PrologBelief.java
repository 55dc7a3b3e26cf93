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
import java.util.concurrent.locks.Lock;
import java.util.concurrent.locks.ReentrantReadWriteLock;

/**
 * The belief of the Goal Manager: ground facts in an indexed Java store, rules in embedded
 * tuProlog engines, the two joined so that Prolog rules see the store's facts.
 *
 * <h2>Where things live</h2>
 * <ul>
 *   <li>Ground facts (asserted, or read from {@code .pl} text) live in a {@link FactStore}, indexed
 *       by functor and by the value of every argument: assert and retract are O(1), a query reads
 *       the smallest bucket among its bound arguments.</li>
 *   <li>Rules and non-ground facts live in a {@link RuleBase}; each engine holds a copy.</li>
 *   <li>A query whose functor has no Prolog clauses and is not a Prolog builtin is answered from
 *       the store without touching Prolog; so is {@code not(p)} for such a {@code p} (negation as
 *       failure). Any other query is solved by tuProlog, where a bridge clause per store functor
 *       hands the store's facts to the rules ({@link StoreBridge}). A functor's store facts come
 *       before the solutions of its rules.</li>
 *   <li>Engines are created on the first query that needs one (a belief without rules may never
 *       start one), so creating and copying beliefs is cheap.</li>
 * </ul>
 *
 * <h2>What Prolog can do here</h2>
 * The engines are built by {@link PrologSandbox} from the builtins a belief needs: Prolog text
 * (rules, queries, directives) cannot reach Java, files, the network, threads, {@code halt}, load
 * libraries, change flags or operators, or change the program, whatever meta-call it goes
 * through. Every evaluation is bounded by {@link PrologLimits}: time, inferences, solutions and
 * the size of terms; exceeding one is a {@link BeliefException} for that query alone.
 *
 * <h2>Threads</h2>
 * A read-write lock guards the store and the rules: store-only queries, {@link #size()} and
 * {@link #copy()} share it, changes take it exclusively; a long store answer and {@link #facts()}
 * are read from the store shared copy-on-write after the lock is let go ({@link StoreAnswer}),
 * so writers never wait for them (a writer copies the pages it writes). A ground question the
 * store alone answers first reads the store without any lock and keeps the answer only when no
 * change began or ended meanwhile ({@link ChangeLock}); the write lock is lent to the state
 * machine ({@link #changeLock()}), which holds it around a change and its history entry. A Prolog query holds
 * it only to take a copy-on-write snapshot of the store and the rule list; it then runs on an
 * engine of its own ({@link EnginePool}, up to {@link PrologLimits#engines()} at once) without any
 * lock of the belief, so a write never waits for a query, however long the query runs.
 *
 * <h2>Limits</h2>
 * Store facts whose functor a Prolog library already defines ({@code member/2}, {@code count/2},
 * ...) are answered from the store but are not visible to rules. Queries cannot change the
 * belief: use {@link #assertFact} and {@link #retractFact}.
 */
public class PrologBelief implements Belief {
    /** Default maximum number of solutions of one Prolog query (guards against endless streams). */
    public static final int DEFAULT_SOLUTION_LIMIT = PrologLimits.DEFAULT.maxSolutions();
    /** Lock-free reads of a ground question before it takes the read lock (each a fraction of a microsecond). */
    private static final int OPTIMISTIC_TRIES = 64;

    // lock, store, rules, ops and the members loading uses: package-private for TheoryLoading
    final ReentrantReadWriteLock lock = new ReentrantReadWriteLock();
    /** The write lock for changes, with the change count that questions read without a lock. */
    final ChangeLock changeLock = new ChangeLock(lock);
    final FactStore store;
    final RuleBase rules;
    /** The operator table Prolog text is read with, once op/3 directives extended it (null: the standard one). */
    OperatorManager ops;
    private volatile PrologLimits limits;
    /** Queries that need Prolog: engines, their program, store snapshots. */
    private final RuleSolver solver = new RuleSolver(this);
    private volatile boolean closed;

    /** An empty belief with the {@link PrologLimits#DEFAULT default limits}. */
    public PrologBelief() {
        this(PrologLimits.DEFAULT);
    }

    /** An empty belief whose Prolog queries may have at most {@code solutionLimit} solutions. */
    public PrologBelief(int solutionLimit) {
        this(PrologLimits.DEFAULT.withMaxSolutions(solutionLimit));
    }

    /** An empty belief whose Prolog evaluations are bounded by {@code limits}. */
    public PrologBelief(PrologLimits limits) {
        this(new FactStore(), new RuleBase(), null, limits);
    }

    private PrologBelief(FactStore store, RuleBase rules, OperatorManager ops, PrologLimits limits) {
        if (limits == null) {
            throw new IllegalArgumentException("limits is null");
        }
        this.store = store;
        this.rules = rules;
        this.ops = ops;
        this.limits = limits;
    }

    /** The bounds of every Prolog query, rule evaluation and directive of this belief. */
    public PrologLimits getLimits() {
        return limits;
    }

    /** Changes the bounds for the queries that start from now on (copies made later inherit them). */
    public void setLimits(PrologLimits limits) {
        if (limits == null) {
            throw new IllegalArgumentException("limits is null");
        }
        this.limits = limits;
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
            changeLock.lock();
            try {
                ensureOpen();
                return addFact(f);
            } finally {
                changeLock.unlock();
            }
        }
        Term clause = Terms.canonicalVariables(f);
        changeLock.lock();
        try {
            ensureOpen();
            return addClause(clause);
        } finally {
            changeLock.unlock();
        }
    }

    /** Caller holds the write lock. */
    boolean addFact(Term f) {
        solver.storeChanging();
        int functors = store.functorCount();
        boolean added = store.add(f);
        if (added && store.functorCount() > functors) {
            solver.functorAdded();
        }
        return added;
    }

    /** Caller holds the write lock. */
    boolean addClause(Term clause) {
        if (!rules.add(clause)) {
            return false;
        }
        solver.clausesAdded();
        return true;
    }

    /**
     * Removes a fact. With variables, every fact that is an instance of the pattern goes: ground
     * facts, and facts with variables asserted before (rules are never removed). Returns true when
     * the belief changed.
     */
    @Override
    public boolean retractFact(Term fact) {
        Term p = checkFact(fact);
        if (!p.isGround()) {
            return !retractMatching(p).isEmpty();
        }
        // the usual change (an effect's retract): no list of what went
        changeLock.lock();
        try {
            ensureOpen();
            solver.storeChanging();
            return store.remove(p);
        } finally {
            changeLock.unlock();
        }
    }

    /**
     * Like {@link #retractFact} but says what was removed: the facts in canonical form, in the
     * order they were held (ground facts first).
     */
    @Override
    public List<Term> retractMatching(Term pattern) {
        Term p = checkFact(pattern);
        changeLock.lock();
        try {
            ensureOpen();
            solver.storeChanging();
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
                solver.clausesRemoved();
            }
            return gone;
        } finally {
            changeLock.unlock();
        }
    }

    @Override
    public void loadProlog(Path file) throws IOException {
        loadTheory(Files.readString(file, StandardCharsets.UTF_8), file.toString());
    }

    /**
     * Loads Prolog text: ground facts go to the fact store, rules and non-ground facts to Prolog,
     * {@code op/3} directives extend the operator table, other directives are goals that must
     * succeed (within the belief's limits) against the belief as it will be once loaded. The whole
     * text is read and its directives run first: a syntax error, a failing or refused directive
     * ({@code :- halt.}, {@code :- load_library(...)}) throws a {@link BeliefException} saying
     * {@code sourceName:line:column: ...} and loads nothing.
     */
    @Override
    public void loadTheory(String prologText, String sourceName) {
        TheoryLoading.load(this, prologText, sourceName);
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
            if (!q.isNegation()) {
                // a fact's question (a precondition): its functor made and looked up once, where
                // storeAnswers and storeHolds would each look it up again; first without a lock
                Functor f = Functor.of(q);
                int held = optimisticHolds(f, q);
                if (held >= 0) {
                    return held == 1;
                }
                changeLock.lockQuestion();
                try {
                    ensureOpen();
                    held = groundAnswer(f, q);
                } finally {
                    lock.readLock().unlock();
                }
                if (held >= 0) {
                    return held == 1;
                }
            } else {
                changeLock.lockQuestion();
                try {
                    ensureOpen();
                    if (storeAnswers(q)) {
                        return storeHolds(q);
                    }
                } finally {
                    lock.readLock().unlock();
                }
            }
        }
        return !ask(query, 1).isEmpty();
    }

    /**
     * {@link #groundAnswer} read without a lock, kept only when no change began or ended meanwhile
     * ({@link ChangeLock#stamp()}); -1 when it must be asked again under the lock. A read that
     * overlapped a change may have seen the store half changed and failed: it is discarded too.
     */
    private int optimisticHolds(Functor f, Term q) {
        // a few tries: two goal threads' effects change the belief all the time, and a change
        // ends within the next microsecond, far sooner than a wait behind it in the read lock
        for (int i = 0; i < OPTIMISTIC_TRIES; i++) {
            long stamp = changeLock.stamp();
            if ((stamp & 1) != 0) {
                Thread.onSpinWait();
                continue;
            }
            if (closed) {
                return -1;
            }
            int held;
            try {
                held = groundAnswer(f, q);
            } catch (RuntimeException e) {
                continue; // a torn read (an index out of bounds, a null): ask again
            }
            if (changeLock.validate(stamp)) {
                return held;
            }
        }
        return -1;
    }

    /**
     * Whether the ground fact {@code q} of functor {@code f} holds by the store alone: 1 or 0; -1
     * when rules or a builtin must answer. Reads only (safe to run without a lock: see above).
     */
    private int groundAnswer(Functor f, Term q) {
        if (rules.defines(f)) {
            return -1;
        }
        int held = store.holdsGround(f, q);
        if (held >= 0) {
            return held;
        }
        return Builtins.isBuiltin(f) ? -1 : 0; // no fact, no rule, no builtin of that name
    }

    private List<Map<Variable, Symbol>> ask(Term query, int max) {
        Term q = Terms.normalize(query);
        List<Variable> keys = Terms.queryVariables(query);
        StoreAnswer answer = null;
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
                // bounded as a Prolog query is; a long answer is read after the lock is let go
                answer = StoreAnswer.prepare(store, q, keys, max, limits.maxSolutions());
            }
        } finally {
            lock.readLock().unlock();
        }
        return answer != null ? answer.finish(query) : solver.solve(q, keys, max, limits);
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

    // ------------------------------------------------------------------ the rest

    /**
     * An independent copy: facts, rules, operators and limits; no engine until the copy needs
     * one. Facts are shared copy-on-write per functor, so a copy costs O(functors), not O(facts).
     */
    @Override
    public PrologBelief copy() {
        lock.readLock().lock();
        try {
            ensureOpen();
            return new PrologBelief(store.copy(), rules.copy(),
                    ops == null ? null : (OperatorManager) ops.clone(), limits);
        } finally {
            lock.readLock().unlock();
        }
    }

    /**
     * The write lock (reentrant; it tries for a moment before it parks; see {@link ChangeLock}): a
     * state machine holds it around a change and its history entry, one lock for both where there
     * were two per effect.
     */
    @Override
    public Lock changeLock() {
        return changeLock;
    }

    /** The ground facts, functor by functor in order of first assertion (canonical form). */
    @Override
    public Set<Term> facts() {
        // read from a copy-on-write copy after the lock is let go: listing a million facts takes
        // seconds, and writers must not wait for it (one that writes meanwhile copies a page or two)
        FactStore copy;
        lock.readLock().lock();
        try {
            ensureOpen();
            copy = store.copy();
        } finally {
            lock.readLock().unlock();
        }
        try {
            return copy.snapshot();
        } finally {
            copy.release();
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

    /**
     * What the belief's idle Prolog engines hold: their libraries and the builtins Prolog text can
     * reach (diagnostics; an engine busy with a query is left out, a belief that never needed
     * Prolog has none).
     */
    public List<EngineInfo> engineInfo() {
        return solver.engineInfo();
    }

    /** Releases the engines and lets copies that share facts with this belief change them in place. */
    @Override
    public void close() {
        changeLock.lock();
        try {
            if (closed) {
                return;
            }
            closed = true;
            solver.close();
            store.release();
        } finally {
            changeLock.unlock();
        }
    }

    void ensureOpen() {
        if (closed) {
            throw new IllegalStateException("belief is closed");
        }
    }

    /** Canonical form of a fact or pattern, refusing what cannot be one. */
    private static Term checkFact(Term fact) {
        if (fact == null) {
            throw new IllegalArgumentException("fact is null");
        }
        if (fact.isNegation() || Builtins.isPrimitive(fact.getName(), fact.size())) {
            throw new BeliefException("not a fact: " + fact);
        }
        return Terms.normalize(fact);
    }
}
