package io.goalmanager.belief;

import io.goalmanager.fol.Term;

/** A predicate indicator {@code name/arity}: the key facts and rules are grouped by. */
record Functor(String name, int arity) {

    static Functor of(Term t) {
        return new Functor(t.getName(), t.size());
    }

    @Override
    public String toString() {
        return name + "/" + arity;
    }
}
