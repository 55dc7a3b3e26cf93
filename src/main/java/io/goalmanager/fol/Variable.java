package io.goalmanager.fol;

import java.util.Map;
import java.util.Objects;
import java.util.Set;

/**
 * A variable: {@code ?object} (role), {@code !start} (local) or Prolog style {@code X}.
 * The name includes its prefix: {@code new Variable("?object").getName()} is {@code "?object"}.
 */
public class Variable extends Symbol {

    public Variable(String name) {
        super(name, null);
    }

    public Variable(String name, String type) {
        super(name, type);
    }

    @Override
    public boolean isVariable() {
        return true;
    }

    @Override
    public boolean isGround() {
        return false;
    }

    @Override
    public boolean isNumber() {
        return false;
    }

    @Override
    public Symbol substitute(Map<Variable, ? extends Symbol> bindings) {
        Symbol value = bindings.get(this);
        if (value == null && type != null) {
            value = bindings.get(new Variable(name));
        }
        return value == null ? this : value;
    }

    @Override
    public void collectVariables(Set<Variable> into) {
        into.add(this);
    }

    @Override
    public Symbol untyped() {
        return type == null ? this : new Variable(name);
    }

    @Override
    public String toString() {
        return type == null ? name : name + ":" + type;
    }

    @Override
    public boolean equals(Object o) {
        if (this == o) {
            return true;
        }
        if (!(o instanceof Variable)) {
            return false;
        }
        Variable v = (Variable) o;
        return name.equals(v.name) && Objects.equals(type, v.type);
    }

    @Override
    public int hashCode() {
        return 7 + name.hashCode() * 31 + (type == null ? 0 : type.hashCode());
    }
}
