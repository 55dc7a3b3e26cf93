package io.goalmanager.belief;

import alice.tuprolog.InvalidTermException;
import alice.tuprolog.OperatorManager;
import alice.tuprolog.Parser;
import alice.tuprolog.Struct;
import alice.tuprolog.Var;
import io.goalmanager.fol.Term;

import java.util.ArrayList;
import java.util.IdentityHashMap;
import java.util.List;

/**
 * Reads Prolog text completely before anything is loaded, so that a syntax error loads nothing
 * (tuProlog's own consult asserts clause by clause and leaves a half-loaded theory behind).
 * Sorts what it reads: ground facts (for the fact store), rules and non-ground facts (for the
 * engine), operator declarations and directives.
 */
final class TheoryParser {

    /** A directive to run once the theory is read: the goal, as written, and the position of its {@code :-}. */
    record Directive(Term goal, String text, int line, int column) {
    }

    /** An operator declaration {@code :- op(Priority, Type, Name)}. */
    record OpDecl(String name, String type, int priority) {
    }

    /** What a theory holds, sorted. */
    static final class Parsed {
        final List<Term> facts = new ArrayList<>();
        final List<Term> clauses = new ArrayList<>();
        final List<OpDecl> ops = new ArrayList<>();
        final List<Directive> directives = new ArrayList<>();

        /** True when the text has facts or clauses for {@code f}. */
        boolean defines(Functor f) {
            for (Term t : facts) {
                if (Functor.of(t).equals(f)) {
                    return true;
                }
            }
            for (Term c : clauses) {
                if (Functor.of(RuleBase.head(c)).equals(f)) {
                    return true;
                }
            }
            return false;
        }
    }

    private TheoryParser() {
    }

    /**
     * Parses {@code text}; {@code ops} is the operator table to read it with (changed by the text's
     * {@code op/3} directives: pass a copy).
     *
     * @throws BeliefException {@code source:line:column: message} for the first error
     */
    static Parsed parse(String text, String source, OperatorManager ops) {
        Parsed out = new Parsed();
        Parser parser = new Parser(ops, text);
        int end = 0;
        int[] lines = lineStarts(text);
        while (true) {
            alice.tuprolog.Term t;
            try {
                t = parser.nextTerm(true);
            } catch (InvalidTermException e) {
                throw new BeliefException(source + ":" + e.line + ":" + e.pos + ": " + e.getMessage(), e);
            } catch (RuntimeException e) {
                throw new BeliefException(source + ":" + parser.getCurrentLine() + ": cannot read the Prolog text: "
                        + e.getMessage(), e);
            }
            if (t == null) {
                return out;
            }
            int[] at = start(text, end, lines);
            end = parser.getCurrentOffset();
            try {
                sort(t.getTerm(), out, ops, at);
            } catch (IllegalArgumentException e) {
                throw new BeliefException(source + ":" + at[0] + ":" + at[1] + ": " + e.getMessage(), e);
            }
        }
    }

    /** Line and column (from 1) of the first character of a term at or after {@code from}: past blanks and comments. */
    static int[] start(String text, int from, int[] lineStarts) {
        int i = from;
        int n = text.length();
        while (i < n) {
            char c = text.charAt(i);
            if (Character.isWhitespace(c)) {
                i++;
            } else if (c == '%') {
                while (i < n && text.charAt(i) != '\n') {
                    i++;
                }
            } else if (c == '/' && i + 1 < n && text.charAt(i + 1) == '*') {
                int close = text.indexOf("*/", i + 2);
                i = close < 0 ? n : close + 2;
            } else {
                break;
            }
        }
        int line = java.util.Arrays.binarySearch(lineStarts, i);
        if (line < 0) {
            line = -line - 2; // the line whose start is the last one before i
        }
        return new int[] {line + 1, i - lineStarts[line] + 1};
    }

    /** The offset at which each line starts. */
    private static int[] lineStarts(String text) {
        int count = 1;
        for (int k = 0; k < text.length(); k++) {
            if (text.charAt(k) == '\n') {
                count++;
            }
        }
        int[] out = new int[count];
        int j = 1;
        for (int k = 0; k < text.length(); k++) {
            if (text.charAt(k) == '\n') {
                out[j++] = k + 1;
            }
        }
        return out;
    }

    private static void sort(alice.tuprolog.Term t, Parsed out, OperatorManager ops, int[] at) {
        if (!(t instanceof Struct)) {
            throw new IllegalArgumentException("not a clause: " + t);
        }
        Struct s = (Struct) t;
        if ((s.getName().equals(":-") || s.getName().equals("?-")) && s.getArity() == 1) {
            directive(s.getArg(0).getTerm(), out, ops, at);
            return;
        }
        if (s.getName().equals("-->") && s.getArity() == 2) {
            throw new IllegalArgumentException("DCG rules (-->) are not supported");
        }
        clause(s, out);
    }

    /** Adds a clause read from the text (or asserted by a directive) to facts or clauses. */
    private static void clause(Struct s, Parsed out) {
        alice.tuprolog.Term head = s;
        alice.tuprolog.Term body = null;
        if (s.getName().equals(":-") && s.getArity() == 2) {
            head = s.getArg(0).getTerm();
            body = s.getArg(1).getTerm();
        }
        if (!(head instanceof Struct)) {
            throw new IllegalArgumentException("a clause head must be an atom or compound term, not " + head);
        }
        Struct h = (Struct) head;
        Functor f = new Functor(h.getName(), h.getArity());
        if (Builtins.isPrimitive(f)) {
            throw new IllegalArgumentException("cannot define " + f + ": it is a Prolog builtin");
        }
        if (body instanceof Var) {
            throw new IllegalArgumentException("the body of " + f + " is a variable");
        }
        boolean isFact = body == null || (body instanceof Struct && ((Struct) body).getName().equals("true")
                && ((Struct) body).getArity() == 0);
        if (isFact && h.isGround()) {
            out.facts.add(Terms.normalize(PrologTerms.fromPrologTop(h)));
        } else if (isFact) {
            out.clauses.add(Terms.canonicalVariables(Terms.normalize(PrologTerms.fromPrologTop(h))));
        } else {
            out.clauses.add(Terms.canonicalVariables(PrologTerms.fromPrologTop(s, new IdentityHashMap<>())));
        }
    }

    private static void directive(alice.tuprolog.Term goal, Parsed out, OperatorManager ops, int[] at) {
        if (!(goal instanceof Struct)) {
            throw new IllegalArgumentException("not a directive: " + goal);
        }
        Struct g = (Struct) goal;
        String name = g.getName();
        int arity = g.getArity();
        if (name.equals("op") && arity == 3) {
            op(g, out, ops);
        } else if ((name.equals("dynamic") || name.equals("discontiguous")) && arity == 1) {
            // every predicate of the belief is dynamic already
        } else if ((name.equals("assert") || name.equals("assertz") || name.equals("asserta")) && arity == 1
                && g.getArg(0).getTerm() instanceof Struct) {
            // loading-time asserts are clauses of the theory: keep them where the belief can see them
            sort(g.getArg(0).getTerm(), out, ops, at);
        } else {
            alice.tuprolog.Term run = name.equals("initialization") && arity == 1 ? g.getArg(0).getTerm() : g;
            if (!(run instanceof Struct)) {
                throw new IllegalArgumentException("not a goal: " + run);
            }
            out.directives.add(new Directive(PrologTerms.fromPrologTop(run), run.toString(), at[0], at[1]));
        }
    }

    private static void op(Struct g, Parsed out, OperatorManager ops) {
        alice.tuprolog.Term prio = g.getArg(0).getTerm();
        alice.tuprolog.Term type = g.getArg(1).getTerm();
        alice.tuprolog.Term names = g.getArg(2).getTerm();
        if (!(prio instanceof alice.tuprolog.Number) || !(type instanceof Struct) || !(names instanceof Struct)) {
            throw new IllegalArgumentException("malformed op/3 directive " + g);
        }
        List<String> list = new ArrayList<>();
        Struct n = (Struct) names;
        if (n.isList()) {
            for (java.util.Iterator<? extends alice.tuprolog.Term> it = n.listIterator(); it.hasNext(); ) {
                alice.tuprolog.Term e = it.next().getTerm();
                if (!(e instanceof Struct) || !((Struct) e).isAtom()) {
                    throw new IllegalArgumentException("malformed op/3 directive " + g);
                }
                list.add(((Struct) e).getName());
            }
        } else {
            list.add(n.getName());
        }
        for (String name : list) {
            OpDecl d = new OpDecl(name, ((Struct) type).getName(), ((alice.tuprolog.Number) prio).intValue());
            ops.opNew(d.name(), d.type(), d.priority());
            out.ops.add(d);
        }
    }
}
