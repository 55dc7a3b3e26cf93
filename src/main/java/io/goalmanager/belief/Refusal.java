package io.goalmanager.belief;

import alice.tuprolog.Int;
import alice.tuprolog.Library;
import alice.tuprolog.PrologError;
import alice.tuprolog.Struct;
import alice.tuprolog.Term;

/**
 * The primitive that stands in the engine for a tuProlog builtin the belief withholds
 * ({@code halt/0}, {@code assertz/1}, {@code load_library/1}, {@code set_prolog_flag/2}, ...): it
 * does nothing but raise {@code permission_error(access, private_procedure, Name/Arity)}, so that
 * a query calling it, by name or through any meta-call, gets a clear error instead of a silent
 * failure. The builtin itself is not in the engine at all: this is a message, not the barrier.
 *
 * <p>Public only because tuProlog calls primitives by reflection; not part of the project's API.
 * One instance per withheld name, never loaded as a library.
 */
public final class Refusal extends Library {
    private static final long serialVersionUID = 1L;

    private final String name;
    private final int arity;
    private final transient BoundedProlog prolog;

    Refusal(BoundedProlog prolog, String key) {
        int slash = key.lastIndexOf('/');
        this.name = key.substring(0, slash);
        this.arity = Integer.parseInt(key.substring(slash + 1));
        this.prolog = prolog;
        setEngine(prolog);
    }

    /** {@code Name/Arity}, as Prolog writes a predicate indicator. */
    String indicator() {
        return name + "/" + arity;
    }

    private boolean refuse() throws PrologError {
        prolog.refused(indicator());
        throw PrologError.permission_error(prolog.getEngineManager(), "access", "private_procedure",
                new Struct("/", new Struct(name), new Int(arity)), new Struct(indicator() + " is not available in the belief"));
    }

    /** The refusal of a withheld builtin of arity 0. @return never */
    public boolean refused_0() throws PrologError {
        return refuse();
    }

    /** Arity 1. @param a ignored @return never */
    public boolean refused_1(Term a) throws PrologError {
        return refuse();
    }

    /** Arity 2. @param a ignored @param b ignored @return never */
    public boolean refused_2(Term a, Term b) throws PrologError {
        return refuse();
    }

    /** Arity 3. @param a ignored @param b ignored @param c ignored @return never */
    public boolean refused_3(Term a, Term b, Term c) throws PrologError {
        return refuse();
    }

    /** Arity 4. @param a ignored @param b ignored @param c ignored @param d ignored @return never */
    public boolean refused_4(Term a, Term b, Term c, Term d) throws PrologError {
        return refuse();
    }

    /** The highest arity a refusal exists for. */
    static final int MAX_ARITY = 4;
}
