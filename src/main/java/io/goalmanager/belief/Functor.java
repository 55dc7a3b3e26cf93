package io.goalmanager.belief;

import io.goalmanager.fol.Term;

/** A predicate indicator {@code name/arity}: the key facts and rules are grouped by. */
record Functor(String name, int arity) {

    static Functor of(Term t) {
        return new Functor(t.getName(), t.size());
    }

    // Written out: a record's generated equals and hashCode go through a method-handle chain that
    // the JIT did not always inline here, and a ground condition's check hashes a functor three times.
    @Override
    public boolean equals(Object o) {
        return o instanceof Functor && ((Functor) o).arity == arity && ((Functor) o).name.equals(name);
    }

    @Override
    public int hashCode() {
        return name.hashCode() * 31 + arity;
    }

    @Override
    public String toString() {
        return name + "/" + arity;
    }
}
