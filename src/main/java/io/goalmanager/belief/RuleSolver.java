package io.goalmanager.belief;

import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;

/**
 * The Prolog side of one {@link PrologBelief}: the engines, the program they load and the store
 * snapshots they read. A query that the fact store cannot answer alone is solved here, on an
 * engine of its own, holding the belief's read lock only while it takes the program and the
 * snapshot; the belief tells this class about its changes (under its write lock) so that the
 * next query reloads what changed.
 */
final class RuleSolver {
    private final PrologBelief belief;
    private final EnginePool engines = new EnginePool();
    /** Bumped when clauses are removed: engines then reload their program. Guarded by the belief's lock. */
    private long ruleEpoch;
    /** The rules as engines load them; null after a change, made again by the next query. */
    private volatile PrologEngine.Program program;
    /** Bumped when a functor appears in the store: engines then bridge it. Guarded by the belief's lock. */
    private long functorGeneration;
    /** The store as the last Prolog queries saw it, until the store changes. Guarded by snapshotLock. */
    private StoreSnapshot snapshot;
    private final Object snapshotLock = new Object();

    RuleSolver(PrologBelief belief) {
        this.belief = belief;
    }

    /** Clauses were added. Caller holds the write lock. */
    void clausesAdded() {
        program = null;
    }

    /** Clauses were removed: engines must drop their program, not just add to it. Caller holds the write lock. */
    void clausesRemoved() {
        ruleEpoch++;
        program = null;
    }

    /** A functor appeared in the store: engines bridge it on their next query. Caller holds the write lock. */
    void functorAdded() {
        functorGeneration++;
    }

    /** The store is about to change: queries after this one take a new snapshot. Caller holds the write lock. */
    void storeChanging() {
        // read without snapshotLock: readers set it under the read lock, which this writer excludes
        if (snapshot == null) {
            return;
        }
        synchronized (snapshotLock) {
            if (snapshot != null) {
                snapshot.retire();
                snapshot = null;
            }
        }
    }

    /** Solves on an engine of the pool, against a snapshot: no lock of the belief is held meanwhile. */
    List<Map<Variable, Symbol>> solve(Term q, List<Variable> keys, int max, PrologLimits lim) {
        long deadline = System.nanoTime() + TimeUnit.MILLISECONDS.toNanos(lim.timeoutMillis());
        List<Variable> vars = new ArrayList<>(keys.size());
        for (Variable k : keys) {
            vars.add((Variable) k.untyped());
        }
        PrologEngine engine = engines.acquire(lim.engines(), deadline, q);
        boolean healthy = false;
        try {
            PrologEngine.Program prog;
            StoreSnapshot snap;
            belief.lock.readLock().lock();
            try {
                belief.ensureOpen();
                prog = program();
                snap = snapshot();
            } finally {
                belief.lock.readLock().unlock();
            }
            try {
                engine.sync(prog, snap.facts, snap.functors);
                List<Map<Variable, Symbol>> out = engine.solve(q, keys, vars, max, lim, deadline);
                healthy = true;
                return out;
            } catch (BeliefException e) {
                healthy = true; // a bound or a Prolog error: the engine is fine
                throw e;
            } finally {
                snap.done();
            }
        } catch (StackOverflowError e) {
            throw new BeliefException("query " + q + ": Prolog recursion too deep", e);
        } catch (BeliefException | IllegalStateException e) {
            throw e;
        } catch (RuntimeException e) {
            throw new BeliefException("query " + q + ": " + e, e);
        } finally {
            if (healthy && !engine.isSpent()) {
                engines.release(engine);
            } else {
                // a Java error inside tuProlog leaves the engine's state unknown, a stopped query
                // leaves its bindings behind: start afresh
                engines.discard();
            }
        }
    }

    /** What the idle engines hold (diagnostics). */
    List<EngineInfo> engineInfo() {
        List<EngineInfo> out = new ArrayList<>();
        for (PrologEngine e : engines.idleEngines()) {
            out.add(e.info());
        }
        return out;
    }

    /** Drops the snapshot and the engines. Caller holds the write lock. */
    void close() {
        storeChanging();
        engines.close();
    }

    /** The rules as engines load them (made again after a change). Caller holds a lock. */
    private PrologEngine.Program program() {
        PrologEngine.Program p = program;
        if (p == null) {
            p = new PrologEngine.Program(ruleEpoch, List.copyOf(belief.rules.clauses()));
            program = p;
        }
        return p;
    }

    /** The store snapshot for a query, taken now if the store changed since the last one. Caller holds the read lock. */
    private StoreSnapshot snapshot() {
        synchronized (snapshotLock) {
            if (snapshot == null) {
                snapshot = new StoreSnapshot(belief.store.copy(), functorGeneration);
            }
            snapshot.use();
            return snapshot;
        }
    }
}
