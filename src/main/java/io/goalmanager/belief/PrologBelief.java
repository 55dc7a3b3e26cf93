package io.goalmanager.belief;

import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Unifier;
import io.goalmanager.fol.Variable;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

/** PLACEHOLDER: naive fact list without rules; to be replaced by the tuProlog-backed belief. */
public class PrologBelief implements Belief {
    private final Set<Term> facts = new LinkedHashSet<>();

    @Override
    public synchronized boolean assertFact(Term fact) {
        return facts.add(fact.untyped());
    }

    @Override
    public synchronized boolean retractFact(Term fact) {
        return facts.removeIf(f -> Unifier.unify(f, fact.untyped()) != null);
    }

    @Override
    public synchronized List<Map<Variable, Symbol>> query(Term query) {
        List<Map<Variable, Symbol>> out = new ArrayList<>();
        if (query.isNegation() && query.get(0) instanceof Term) {
            if (query((Term) query.get(0)).isEmpty()) {
                out.add(new HashMap<>());
            }
            return out;
        }
        Term q = query.untyped();
        for (Term f : facts) {
            Map<Variable, Symbol> b = Unifier.unify(q, f);
            if (b != null) {
                Map<Variable, Symbol> m = new HashMap<>();
                for (Variable v : query.getVariables()) {
                    Symbol val = Unifier.resolve(v.untyped(), b);
                    if (!val.isVariable()) {
                        m.put(v, val);
                    }
                }
                out.add(m);
            }
        }
        return out;
    }

    @Override
    public boolean holds(Term query) {
        return !query(query).isEmpty();
    }

    @Override
    public void loadProlog(Path file) {
        throw new UnsupportedOperationException("placeholder");
    }

    @Override
    public void loadTheory(String prologText, String sourceName) {
        throw new UnsupportedOperationException("placeholder");
    }

    @Override
    public synchronized Belief copy() {
        PrologBelief b = new PrologBelief();
        b.facts.addAll(facts);
        return b;
    }

    @Override
    public synchronized Set<Term> facts() {
        return new LinkedHashSet<>(facts);
    }

    @Override
    public synchronized int size() {
        return facts.size();
    }

    @Override
    public void close() {
    }
}
