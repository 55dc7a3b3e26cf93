package io.goalmanager.belief;

import alice.tuprolog.Struct;
import alice.tuprolog.Var;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;

/**
 * One query on one engine: its goal and answer template, its bounds and what it has used, the
 * answers read so far, and why it stopped. Touched only by the thread running the query.
 */
final class QueryRun {
    /** How deep terms may nest before they are refused (tuProlog and the FOL terms recurse on them). */
    static final int MAX_DEPTH = 10_000;

    private final Term query;
    private final alice.tuprolog.Term goal;
    private final List<Variable> keys;
    private final Var[] template;
    private final int max;
    private final PrologLimits limits;
    private final long deadline;

    private long steps;
    private long inferences;
    private final List<Map<Variable, Symbol>> answers = new ArrayList<>();
    /** Why the engine was stopped, or null. */
    private String stopped;
    /** A bound an answer broke (too many solutions, too large), or null. */
    private String answerError;
    /** The withheld builtin the query last called. */
    private String refused;
    /** The message of the last Prolog error raised (tuProlog reports it to a listener). */
    private String prologError;
    /** Nodes left in the budget of the term being checked. */
    private long left;
    private String tooBig;

    /**
     * @param template the engine variable of each key (null: the key does not occur)
     * @param deadline {@link System#nanoTime()} by which the query must be done
     */
    QueryRun(Term query, alice.tuprolog.Term goal, List<Variable> keys, Var[] template, int max,
            PrologLimits limits, long deadline) {
        this.query = query;
        this.goal = goal;
        this.keys = keys;
        this.template = template;
        this.max = max;
        this.limits = limits;
        this.deadline = deadline;
    }

    alice.tuprolog.Term goal() {
        return goal;
    }

    boolean isStopped() {
        return stopped != null;
    }

    long inferences() {
        return inferences;
    }

    // ------------------------------------------------------------------ bounds, checked by the engine's step hook

    /** A step of the engine; true when the query must stop now. */
    boolean step() {
        if ((++steps & 31) == 0 && System.nanoTime() - deadline > 0) {
            return stop("exceeded " + limits.timeoutMillis() + " ms");
        }
        return false;
    }

    /** A goal is evaluated (a call, or a retry on backtracking); true when the query must stop now. */
    boolean inference() {
        if (++inferences > limits.maxInferences()) {
            return stop("exceeded " + limits.maxInferences() + " inferences");
        }
        return false;
    }

    /**
     * A goal is about to be evaluated: refuses arguments whose tree is larger than the bound
     * (tuProlog walks an argument whole when it binds it, and shared subterms make the walk
     * exponential in the term's size in memory). A builtin (copy_term/2, atom_chars/2, findall's
     * copies, ...) does work and allocates in proportion to its arguments in one step, which no
     * other bound can interrupt: their size is charged to the inference budget, so that the
     * terms one query can copy are bounded in total, not only one by one. True when the query
     * must stop now.
     */
    boolean checkGoal(Struct g) {
        int n = g.getArity();
        if (n == 0) {
            return false;
        }
        // accumulators the libraries pass on at every step: checked where they are made, not each time
        int skip = (n == 2 && (g.getName().equals("$append") || g.getName().equals(StoreBridge.MEMBER))) ? 1 : -1;
        boolean charge = g.isPrimitive();
        for (int i = 0; i < n; i++) {
            if (i == skip) {
                continue;
            }
            if (!fits(g.getArg(i))) {
                return stop("called " + g.getName() + "/" + n + " with an argument " + tooBig);
            }
            if (charge) {
                inferences += limits.maxTermSize() - left - 1;
            }
        }
        if (charge && inferences > limits.maxInferences()) {
            return stop("exceeded " + limits.maxInferences() + " inferences");
        }
        return false;
    }

    private boolean stop(String why) {
        if (stopped == null) {
            stopped = why;
        }
        return true;
    }

    /** True when {@code t} is within the term size, depth and atom length bounds. */
    private boolean fits(alice.tuprolog.Term t) {
        left = limits.maxTermSize();
        return visit(t, 0);
    }

    private boolean visit(alice.tuprolog.Term t, int depth) {
        while (true) {
            t = t.getTerm();
            if (--left < 0) {
                tooBig = "of more than " + limits.maxTermSize() + " nodes";
                return false;
            }
            if (!(t instanceof Struct)) {
                return true;
            }
            Struct s = (Struct) t;
            int chars = s.getName().length();
            if (chars > limits.maxAtomLength()) {
                tooBig = "holding an atom of more than " + limits.maxAtomLength() + " characters";
                return false;
            }
            // a long name weighs like the list of characters a builtin may make of it
            left -= chars >> 4;
            if (left < 0) {
                tooBig = "of more than " + limits.maxTermSize() + " nodes";
                return false;
            }
            int n = s.getArity();
            if (n == 0) {
                return true;
            }
            if (depth > MAX_DEPTH) {
                tooBig = "nested deeper than " + MAX_DEPTH;
                return false;
            }
            // the last argument iteratively: lists nest there
            for (int i = 0; i < n - 1; i++) {
                if (!visit(s.getArg(i), depth + 1)) {
                    return false;
                }
            }
            t = s.getArg(n - 1);
            depth++;
        }
    }

    // ------------------------------------------------------------------ answers

    /** Reads the bindings of one solution; true when no more solutions are wanted. */
    boolean answer() {
        Map<Variable, Symbol> m = new HashMap<>(keys.size() * 2);
        Map<Var, Variable> back = new IdentityHashMap<>();
        left = limits.maxTermSize();
        for (int i = 0; i < template.length; i++) {
            Var v = template[i];
            if (v == null) {
                continue;
            }
            alice.tuprolog.Term value = v.getTerm();
            if (value instanceof Var) {
                continue;
            }
            Symbol s = read(value, back, 0);
            if (s == null) {
                answerError = "an answer " + tooBig;
                return true;
            }
            m.put(keys.get(i), s);
        }
        answers.add(m);
        if (answers.size() >= max) {
            return true;
        }
        if (answers.size() >= limits.maxSolutions()) {
            answerError = "has more than " + limits.maxSolutions() + " solutions";
            return true;
        }
        return false;
    }

    /** A bound term as FOL within the node budget; null when it is too large. */
    private Symbol read(alice.tuprolog.Term t, Map<Var, Variable> back, int depth) {
        t = t.getTerm();
        if (--left < 0) {
            tooBig = "has more than " + limits.maxTermSize() + " nodes";
            return null;
        }
        if (depth > MAX_DEPTH) {
            tooBig = "is nested deeper than " + MAX_DEPTH;
            return null;
        }
        if (t instanceof Struct && ((Struct) t).getName().length() > limits.maxAtomLength()) {
            tooBig = "holds an atom of more than " + limits.maxAtomLength() + " characters";
            return null;
        }
        if (!(t instanceof Struct) || ((Struct) t).getArity() == 0) {
            return PrologTerms.fromProlog(t, back);
        }
        Struct s = (Struct) t;
        List<Symbol> args = new ArrayList<>(s.getArity());
        for (int i = 0; i < s.getArity(); i++) {
            Symbol a = read(s.getArg(i), back, depth + 1);
            if (a == null) {
                return null;
            }
            args.add(a);
        }
        return new io.goalmanager.fol.Predicate(s.getName(), args);
    }

    // ------------------------------------------------------------------ the outcome

    void refused(String indicator) {
        refused = indicator;
    }

    void prologError(String message) {
        prologError = message;
    }

    /**
     * The answers, or the error the query ended with.
     *
     * @param halted whether the engine ended on an uncaught Prolog error
     */
    List<Map<Variable, Symbol>> result(boolean halted) {
        if (stopped != null) {
            throw new BeliefException("query " + query + " " + stopped);
        }
        if (answerError != null) {
            throw new BeliefException("query " + query + " " + answerError);
        }
        if (halted) {
            if (refused != null) {
                throw new BeliefException("query " + query + ": " + refused + " is not available in the belief"
                        + " (its Prolog cannot reach Java or files, halt, load libraries, change flags or"
                        + " operators, or change the database: use assertFact / retractFact)");
            }
            throw new BeliefException("Prolog error in query " + query + (prologError == null ? "" : ": " + prologError));
        }
        return answers;
    }
}
