package io.goalmanager.fol;

import java.util.Map;
import java.util.Objects;
import java.util.Set;

/**
 * A first-order constant: a name with an optional semantic type ({@code cup:physobj}).
 *
 * <p>Symbols are immutable and compare by value. The type travels with the symbol on the Goal
 * Manager's side; the belief ignores it ({@code docs/semantics.md#values}). Subclasses: {@link Variable} and
 * {@link Term} (compound terms), {@link Predicate}.
 */
public class Symbol {
    protected final String name;
    protected final String type;

    /** A constant without a semantic type. The name is taken literally (no parsing). */
    public Symbol(String name) {
        this(name, null);
    }

    /** A constant with a semantic type, for example {@code new Symbol("cup", "physobj")}. */
    public Symbol(String name, String type) {
        this.name = Objects.requireNonNull(name, "name");
        this.type = (type == null || type.isEmpty()) ? null : type;
    }

    /** The name, without the type. */
    public String getName() {
        return name;
    }

    /** The semantic type, or {@code null} when the symbol has none. */
    public String getType() {
        return type;
    }

    public boolean hasType() {
        return type != null;
    }

    public boolean isVariable() {
        return false;
    }

    public boolean isTerm() {
        return false;
    }

    /** True when no variable occurs in this symbol. */
    public boolean isGround() {
        return true;
    }

    /** True when this symbol's name is a number ({@code 3}, {@code -2.5}). */
    public boolean isNumber() {
        return Lexing.isNumber(name);
    }

    /** The same symbol with the variables in {@code bindings} replaced by their values. */
    public Symbol substitute(Map<Variable, ? extends Symbol> bindings) {
        return this;
    }

    /** Adds the variables occurring in this symbol to {@code into}. */
    public void collectVariables(Set<Variable> into) {
        // a constant has none
    }

    /** The same symbol without its semantic type (what the belief sees). */
    public Symbol untyped() {
        return type == null ? this : new Symbol(name);
    }

    /**
     * Canonical text: the name (quoted when it is not a plain identifier or number) and the type.
     * {@link Fol#parse(String)} reads it back to an equal symbol.
     */
    @Override
    public String toString() {
        String n = Lexing.quoteConstant(name);
        return type == null ? n : n + ":" + type;
    }

    @Override
    public boolean equals(Object o) {
        if (this == o) {
            return true;
        }
        if (o == null || o.getClass() != Symbol.class || getClass() != Symbol.class) {
            return false;
        }
        Symbol s = (Symbol) o;
        return name.equals(s.name) && Objects.equals(type, s.type);
    }

    @Override
    public int hashCode() {
        return name.hashCode() * 31 + (type == null ? 0 : type.hashCode());
    }
}
