package io.goalmanager.fol;

import java.util.List;

/**
 * A predicate: a term used as a statement about the world ({@code on(table,mug)}), the form goals,
 * conditions and effects take. Equal to a {@link Term} with the same name and arguments.
 */
public class Predicate extends Term {

    public Predicate(String name, Symbol... args) {
        super(name, args);
    }

    public Predicate(String name, List<? extends Symbol> args) {
        super(name, args);
    }

    /** Parses text such as {@code on(table,?object)}; a bare name is a nullary predicate. */
    public static Predicate parse(String text) {
        return Fol.parsePredicate(text);
    }

    @Override
    protected Term withArgs(List<Symbol> newArgs) {
        return new Predicate(name, newArgs);
    }

    @Override
    public Predicate substitute(java.util.Map<Variable, ? extends Symbol> bindings) {
        return (Predicate) super.substitute(bindings);
    }

    @Override
    public Predicate untyped() {
        return (Predicate) super.untyped();
    }

    /** Views any term as a predicate (the same term when it already is one). */
    public static Predicate of(Term t) {
        return t instanceof Predicate ? (Predicate) t : new Predicate(t);
    }

    /** The predicate of a term's name and arguments (shared: both are immutable). */
    private Predicate(Term t) {
        super(t);
    }
}
