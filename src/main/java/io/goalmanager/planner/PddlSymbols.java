package io.goalmanager.planner;

import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;

import java.util.Collection;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * What a translation names in PDDL: the predicates, the objects (and which of them the domain's
 * actions name, its constants), the semantic types, and their PDDL names. One instance per
 * translation.
 */
final class PddlSymbols {
    private final PddlNames names = new PddlNames();
    private final List<String> notes;
    /** Predicate functor (name/arity) -> its atom's name and arity, in first-use order. */
    private final Map<String, Term> predicates = new LinkedHashMap<>();
    /** Object (untyped) -> the symbol the plan gives back (typed when a type is known). */
    private final Map<Symbol, Symbol> objects = new LinkedHashMap<>();
    private final Set<Symbol> domainConstants = new LinkedHashSet<>();
    private final Set<String> semanticTypes = new LinkedHashSet<>();

    /** @param notes where a symbol written with two types is noted */
    PddlSymbols(List<String> notes) {
        this.notes = notes;
        names.reserve("type:" + PddlTranslator.UNTYPED, PddlTranslator.UNTYPED);
        names.reserve("type:" + PddlTranslator.NUMBER, PddlTranslator.NUMBER);
        names.reserve("pred:" + PddlTranslator.REACHED, PddlTranslator.REACHED);
        names.reserve("action:" + PddlTranslator.REACH, PddlTranslator.REACH);
        names.reserve("domain", PddlTranslator.DOMAIN);
    }

    /** The PDDL name of an action (one namespace with everything else). */
    String actionName(Object key, String hint) {
        return names.name(key, hint);
    }

    // ------------------------------------------------------------------ predicates

    void declare(Term atom) {
        predicates.putIfAbsent(atom.getFunctor(), atom);
    }

    Collection<Term> predicates() {
        return predicates.values();
    }

    String predicateName(Term atom) {
        return names.name("pred:" + atom.getFunctor(), atom.getName() + (sameNameOtherArity(atom) ? "_" + atom.size() : ""));
    }

    private boolean sameNameOtherArity(Term atom) {
        for (Term t : predicates.values()) {
            if (t.getName().equals(atom.getName()) && t.size() != atom.size()) {
                return true;
            }
        }
        return false;
    }

    // ------------------------------------------------------------------ objects and types

    /** Registers an object; {@code inDomain} when an action names it (a PDDL constant). */
    void object(Symbol s, boolean inDomain) {
        Symbol key = s.untyped();
        Symbol known = objects.get(key);
        if (known == null || (!known.hasType() && s.hasType())) {
            objects.put(key, s);
        } else if (s.hasType() && known.hasType() && !s.getType().equals(known.getType())) {
            notes.add(key + " is written both as " + known + " and as " + s + "; the planner takes it as " + known);
        }
        Symbol typed = objects.get(key);
        if (typed.hasType()) {
            semanticTypes.add(typed.getType());
        }
        if (inDomain) {
            domainConstants.add(key);
        }
    }

    /** Every object (untyped) and the symbol the plan gives back for it, in first-use order. */
    Map<Symbol, Symbol> objects() {
        return objects;
    }

    Set<Symbol> domainConstants() {
        return domainConstants;
    }

    Set<String> semanticTypes() {
        return semanticTypes;
    }

    String objectName(Symbol key) {
        return names.name("obj:" + key, key instanceof Term ? key.toString() : key.getName());
    }

    String typeName(String semanticType) {
        semanticTypes.add(semanticType);
        return names.name("type:" + semanticType, semanticType);
    }

    String objectType(Symbol key) {
        Symbol s = objects.get(key);
        if (s != null && s.hasType()) {
            return typeName(s.getType());
        }
        return key.isNumber() ? PddlTranslator.NUMBER : PddlTranslator.UNTYPED;
    }
}
