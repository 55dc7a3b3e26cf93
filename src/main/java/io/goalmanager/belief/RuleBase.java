package io.goalmanager.belief;

import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;

import java.util.ArrayList;
import java.util.Collection;
import java.util.Iterator;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.concurrent.ConcurrentHashMap;

/**
 * What the belief hands to Prolog: rules ({@code head :- body}) and non-ground facts, in FOL form
 * and load order. Kept on the Java side (not only inside the engine) so that a copy or a rebuilt
 * engine gets exactly the same program, and so that "which functors have clauses" is a map lookup.
 * Not thread-safe: guarded by {@link PrologBelief}'s lock.
 */
final class RuleBase {
    /** In load order; a set because loading the same clause twice must not double its solutions. */
    private final LinkedHashSet<Term> clauses;
    /** Clauses per head functor; concurrent, because a belief's lock-free ground question asks {@link #defines}. */
    private final ConcurrentHashMap<Functor, Integer> counts;

    RuleBase() {
        this.clauses = new LinkedHashSet<>();
        this.counts = new ConcurrentHashMap<>();
    }

    private RuleBase(RuleBase from) {
        this.clauses = new LinkedHashSet<>(from.clauses);
        this.counts = new ConcurrentHashMap<>(from.counts);
    }

    /** An independent copy (the FOL clauses are immutable and shared). */
    RuleBase copy() {
        return new RuleBase(this);
    }

    static boolean isRule(Term clause) {
        return clause.getName().equals(":-") && clause.size() == 2;
    }

    /** The head of a rule, or the clause itself for a fact. */
    static Term head(Term clause) {
        if (isRule(clause)) {
            Symbol h = clause.get(0);
            return h instanceof Term ? (Term) h : new io.goalmanager.fol.Predicate(h.getName());
        }
        return clause;
    }

    /** True when some clause has this functor as its head. */
    boolean defines(Functor f) {
        return counts.containsKey(f);
    }

    boolean isEmpty() {
        return clauses.isEmpty();
    }

    Collection<Term> clauses() {
        return clauses;
    }

    /** Adds a clause (variables named canonically); false when the same clause is already there. */
    boolean add(Term clause) {
        if (!clauses.add(clause)) {
            return false;
        }
        counts.merge(Functor.of(head(clause)), 1, Integer::sum);
        return true;
    }

    /** Removes the facts (not rules) that are instances of {@code pattern}; returns them. */
    List<Term> removeFactsMatching(Pattern pattern) {
        Functor f = pattern.functor();
        List<Term> gone = new ArrayList<>();
        if (!counts.containsKey(f)) {
            return gone;
        }
        Symbol[] values = new Symbol[pattern.slotCount()];
        for (Iterator<Term> it = clauses.iterator(); it.hasNext(); ) {
            Term c = it.next();
            if (!isRule(c) && Functor.of(c).equals(f) && pattern.match(c, values)) {
                it.remove();
                gone.add(c);
            }
        }
        for (int i = 0; i < gone.size(); i++) {
            counts.computeIfPresent(f, (k, n) -> n == 1 ? null : n - 1);
        }
        return gone;
    }
}
