package io.goalmanager.fol;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.RandomAccess;
import java.util.Set;

/**
 * A compound term {@code name(arg1,...,argN)}; with no arguments it is the nullary {@code name()}.
 * Immutable, equal by name and arguments ({@link Term} and {@link Predicate} compare alike).
 */
public class Term extends Symbol {
    private final List<Symbol> args;
    private final boolean ground;
    private int hash;
    private String functor;

    public Term(String name, Symbol... args) {
        this(name, Arrays.asList(args));
    }

    public Term(String name, List<? extends Symbol> args) {
        super(name, null);
        if (args.getClass() == IMMUTABLE_SMALL && !args.isEmpty()) {
            // already a compact immutable list (which holds no nulls): shared, not copied again
            @SuppressWarnings("unchecked")
            List<Symbol> shared = (List<Symbol>) args;
            this.args = shared;
            this.ground = shared.get(0).isGround() && (shared.size() == 1 || shared.get(1).isGround());
            return;
        }
        List<? extends Symbol> in = args instanceof RandomAccess ? args : new ArrayList<>(args);
        int n = in.size();
        // List.of: one compact object (fields inline up to two elements) instead of wrapper + list +
        // array; fewer objects to chase when terms are compared in large hash sets. Up to two
        // arguments (nearly every goal and fact) without a copy array or an iterator in between.
        if (n == 0) {
            this.args = List.of();
            this.ground = true;
        } else if (n == 1) {
            Symbol a = argument(name, in, 0);
            this.args = List.of(a);
            this.ground = a.isGround();
        } else if (n == 2) {
            Symbol a = argument(name, in, 0);
            Symbol b = argument(name, in, 1);
            this.args = List.of(a, b);
            this.ground = a.isGround() && b.isGround();
        } else {
            Symbol[] copy = new Symbol[n];
            boolean g = true;
            for (int i = 0; i < n; i++) {
                copy[i] = argument(name, in, i);
                g &= copy[i].isGround();
            }
            this.args = List.of(copy);
            this.ground = g;
        }
    }

    /** The class of {@code List.of(a)} and {@code List.of(a, b)}: what substitute hands withArgs. */
    private static final Class<?> IMMUTABLE_SMALL = List.of(1).getClass();

    /** A term with the name and arguments of {@code source}, sharing its (immutable) argument list. */
    Term(Term source) {
        super(source.name, null);
        this.args = source.args;
        this.ground = source.ground;
    }

    private static Symbol argument(String name, List<? extends Symbol> args, int i) {
        Symbol a = args.get(i);
        if (a == null) {
            throw new IllegalArgumentException("null argument in term " + name);
        }
        return a;
    }

    /** The arguments, in order (unmodifiable). */
    public List<Symbol> getArgs() {
        return args;
    }

    public Symbol get(int i) {
        return args.get(i);
    }

    public int size() {
        return args.size();
    }

    /** {@code name/arity}, the key the belief and the action database index by. */
    public String getFunctor() {
        String f = functor;
        if (f == null) {
            f = name + "/" + args.size();
            functor = f;
        }
        return f;
    }

    @Override
    public boolean isTerm() {
        return true;
    }

    @Override
    public boolean isGround() {
        return ground;
    }

    @Override
    public boolean isNumber() {
        return false;
    }

    /** True for {@code not(p)} with one argument. */
    public boolean isNegation() {
        return args.size() == 1 && (name.equals("not") || name.equals("~"));
    }

    /** Creates a term of the same kind (Term or Predicate) with other arguments. */
    protected Term withArgs(List<Symbol> newArgs) {
        return new Term(name, newArgs);
    }

    @Override
    public Term substitute(Map<Variable, ? extends Symbol> bindings) {
        if (ground || bindings.isEmpty()) {
            return this;
        }
        int n = args.size();
        if (n == 1) {
            Symbol a = args.get(0);
            Symbol b = a.substitute(bindings);
            return b == a ? this : withArgs(List.of(b));
        }
        if (n == 2) {
            Symbol a0 = args.get(0);
            Symbol a1 = args.get(1);
            Symbol b0 = a0.substitute(bindings);
            Symbol b1 = a1.substitute(bindings);
            return b0 == a0 && b1 == a1 ? this : withArgs(List.of(b0, b1));
        }
        Symbol[] out = null;
        for (int i = 0; i < n; i++) {
            Symbol a = args.get(i);
            Symbol b = a.substitute(bindings);
            if (b != a && out == null) {
                out = new Symbol[n];
                for (int j = 0; j < i; j++) {
                    out[j] = args.get(j);
                }
            }
            if (out != null) {
                out[i] = b;
            }
        }
        return out == null ? this : withArgs(Arrays.asList(out));
    }

    @Override
    public void collectVariables(Set<Variable> into) {
        if (!ground) {
            for (Symbol a : args) {
                a.collectVariables(into);
            }
        }
    }

    /** The variables of this term in order of first occurrence. */
    public Set<Variable> getVariables() {
        Set<Variable> vars = new LinkedHashSet<>();
        collectVariables(vars);
        return vars;
    }

    @Override
    public Term untyped() {
        List<Symbol> out = new ArrayList<>(args.size());
        boolean changed = false;
        for (Symbol a : args) {
            Symbol u = a.untyped();
            changed |= u != a;
            out.add(u);
        }
        return changed ? withArgs(out) : this;
    }

    @Override
    public String toString() {
        StringBuilder sb = new StringBuilder();
        appendTo(sb);
        return sb.toString();
    }

    void appendTo(StringBuilder sb) {
        sb.append(Lexing.quoteIfNeeded(name)).append('(');
        for (int i = 0; i < args.size(); i++) {
            if (i > 0) {
                sb.append(',');
            }
            Symbol a = args.get(i);
            if (a instanceof Term) {
                ((Term) a).appendTo(sb);
            } else {
                sb.append(a);
            }
        }
        sb.append(')');
    }

    @Override
    public boolean equals(Object o) {
        if (this == o) {
            return true;
        }
        if (!(o instanceof Term)) {
            return false;
        }
        Term t = (Term) o;
        return name.equals(t.name) && args.equals(t.args);
    }

    @Override
    public int hashCode() {
        int h = hash;
        if (h == 0) {
            h = 13 + name.hashCode() * 31 + args.hashCode();
            hash = h;
        }
        return h;
    }
}
