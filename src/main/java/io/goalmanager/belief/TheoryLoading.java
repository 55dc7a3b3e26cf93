package io.goalmanager.belief;

import alice.tuprolog.OperatorManager;
import io.goalmanager.fol.Term;

/**
 * Loading Prolog text into a {@link PrologBelief} ({@link PrologBelief#loadTheory}): the text is
 * parsed outside the belief's lock, its directives are checked on a trial copy with the text
 * loaded, and only then is it installed, under the belief's write lock.
 */
final class TheoryLoading {
    private TheoryLoading() {
    }

    /** What {@link PrologBelief#loadTheory} does. */
    static void load(PrologBelief belief, String prologText, String sourceName) {
        OperatorManager readWith;
        belief.lock.readLock().lock();
        try {
            belief.ensureOpen();
            readWith = belief.ops == null ? Builtins.defaultOperators() : (OperatorManager) belief.ops.clone();
        } finally {
            belief.lock.readLock().unlock();
        }
        // parsing is the slow part: done outside the lock
        TheoryParser.Parsed parsed = TheoryParser.parse(prologText, sourceName, readWith);
        if (!parsed.directives.isEmpty()) {
            // directives cannot change anything: they are checks, made on a copy with the text loaded
            PrologBelief trial = belief.copy();
            try {
                install(trial, parsed);
                for (TheoryParser.Directive d : parsed.directives) {
                    check(trial, d, sourceName, parsed);
                }
            } finally {
                trial.close();
            }
        }
        install(belief, parsed);
    }

    private static void install(PrologBelief belief, TheoryParser.Parsed parsed) {
        belief.changeLock.lock();
        try {
            belief.ensureOpen();
            if (!parsed.ops.isEmpty()) {
                OperatorManager next = belief.ops == null ? Builtins.defaultOperators() : (OperatorManager) belief.ops.clone();
                for (TheoryParser.OpDecl d : parsed.ops) {
                    next.opNew(d.name(), d.type(), d.priority());
                }
                belief.ops = next;
            }
            for (Term f : parsed.facts) {
                belief.addFact(f);
            }
            for (Term c : parsed.clauses) {
                belief.addClause(c);
            }
        } finally {
            belief.changeLock.unlock();
        }
    }

    /** Runs one directive of a theory being loaded (on the trial copy). */
    private static void check(PrologBelief belief, TheoryParser.Directive d, String source, TheoryParser.Parsed parsed) {
        String where = source + ":" + d.line() + ":" + d.column() + ": directive " + d.text();
        boolean ok;
        try {
            ok = belief.holds(d.goal());
        } catch (BeliefException e) {
            String m = e.getMessage();
            String prefix = "query " + d.goal();
            throw new BeliefException(where + (m.startsWith(prefix) ? m.substring(prefix.length()) : ": " + m), e);
        }
        if (!ok) {
            Functor f = Functor.of(d.goal());
            boolean known = Builtins.isBuiltin(f) || parsed.defines(f);
            belief.lock.readLock().lock();
            try {
                known |= belief.rules.defines(f) || belief.store.hasFunctor(f);
            } finally {
                belief.lock.readLock().unlock();
            }
            throw new BeliefException(where + " failed" + (known ? "" : ": " + f
                    + " is no predicate of the belief (it has no Java, I/O or other tuProlog libraries)"));
        }
    }
}
