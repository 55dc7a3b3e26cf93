package io.goalmanager.fol;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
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
        Symbol[] copy = new Symbol[args.size()];
        boolean g = true;
        int i = 0;
        for (Symbol a : args) {
            if (a == null) {
                throw new IllegalArgumentException("null argument in term " + name);
            }
            copy[i++] = a;
            g &= a.isGround();
        }
        // List.of: one compact object (fields inline up to two elements) instead of wrapper + list +
        // array; fewer objects to chase when terms are compared in large hash sets
        this.args = List.of(copy);
        this.ground = g;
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
        List<Symbol> out = null;
        for (int i = 0; i < args.size(); i++) {
            Symbol a = args.get(i);
            Symbol b = a.substitute(bindings);
            if (b != a && out == null) {
                out = new ArrayList<>(args.subList(0, i));
            }
            if (out != null) {
                out.add(b);
            }
        }
        return out == null ? this : withArgs(out);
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
