package io.goalmanager.belief;

/**
 * The bounds of every Prolog evaluation of a belief: a query, a condition check through rules, a
 * directive of a loaded theory. A query that exceeds one fails alone with a {@link BeliefException}
 * naming the bound ({@code query loop(1) exceeded 2000 ms}); the belief, its other queries and its
 * writers are not held up by it.
 *
 * <ul>
 *   <li>{@code timeoutMillis}: wall-clock time of one query, waiting for a free engine included.</li>
 *   <li>{@code maxInferences}: the work of one query: each goal evaluated (a call, or a retry on
 *       backtracking) counts one, and a builtin counts the size of its compound arguments too
 *       ({@code copy_term/2} of a term of 50,000 nodes counts 50,000), since it copies or walks
 *       them in one step. This bounds time independently of the machine's load, and memory: a
 *       runaway query keeps at most some tens of bytes alive per unit.</li>
 *   <li>{@code maxSolutions}: solutions one query may have; more is an error (an endless stream
 *       such as {@code repeat}).</li>
 *   <li>{@code maxTermSize}: nodes (atoms, numbers, variables, compound terms, counted as a tree:
 *       shared subterms count each time they occur) of any argument of a goal and of an answer.
 *       Bounds the work of a single builtin step, which the other limits cannot interrupt.</li>
 *   <li>{@code maxAtomLength}: characters of any atom in a goal's arguments or an answer.</li>
 *   <li>{@code engines}: tuProlog engines of one belief, created on demand; that many queries
 *       through Prolog run at the same time, the next one waits (within its time bound).</li>
 * </ul>
 *
 * @param timeoutMillis  wall-clock bound of one query in milliseconds
 * @param maxInferences  goals one query may call
 * @param maxSolutions   solutions one query may have
 * @param maxTermSize    nodes of one goal argument or answer
 * @param maxAtomLength  characters of one atom
 * @param engines        engines that may run queries at the same time
 */
public record PrologLimits(long timeoutMillis, long maxInferences, int maxSolutions, int maxTermSize,
        int maxAtomLength, int engines) {

    /**
     * The defaults: 2 s, 2,000,000 inferences, 100,000 solutions, terms of 1,000,000 nodes, atoms
     * of 1,000,000 characters, 4 engines. A runaway query then keeps about 100 MB alive at most
     * while it runs (measured: 51 MB at 1,000,000 inferences of {@code length(L, 100000000)}) and
     * nothing once stopped.
     */
    public static final PrologLimits DEFAULT = new PrologLimits(2_000, 2_000_000, 100_000, 1_000_000, 1_000_000, 4);

    /** Checks that every bound is positive. */
    public PrologLimits {
        positive(timeoutMillis, "timeoutMillis");
        positive(maxInferences, "maxInferences");
        positive(maxSolutions, "maxSolutions");
        positive(maxTermSize, "maxTermSize");
        positive(maxAtomLength, "maxAtomLength");
        positive(engines, "engines");
    }

    private static void positive(long v, String name) {
        if (v < 1) {
            throw new IllegalArgumentException(name + " must be positive, got " + v);
        }
    }

    /** These limits with another time bound. */
    public PrologLimits withTimeoutMillis(long ms) {
        return new PrologLimits(ms, maxInferences, maxSolutions, maxTermSize, maxAtomLength, engines);
    }

    /** These limits with another inference bound. */
    public PrologLimits withMaxInferences(long n) {
        return new PrologLimits(timeoutMillis, n, maxSolutions, maxTermSize, maxAtomLength, engines);
    }

    /** These limits with another solution bound. */
    public PrologLimits withMaxSolutions(int n) {
        return new PrologLimits(timeoutMillis, maxInferences, n, maxTermSize, maxAtomLength, engines);
    }

    /** These limits with another term size bound. */
    public PrologLimits withMaxTermSize(int n) {
        return new PrologLimits(timeoutMillis, maxInferences, maxSolutions, n, maxAtomLength, engines);
    }

    /** These limits with another atom length bound. */
    public PrologLimits withMaxAtomLength(int n) {
        return new PrologLimits(timeoutMillis, maxInferences, maxSolutions, maxTermSize, n, engines);
    }

    /** These limits with another number of engines. */
    public PrologLimits withEngines(int n) {
        return new PrologLimits(timeoutMillis, maxInferences, maxSolutions, maxTermSize, maxAtomLength, n);
    }
}
