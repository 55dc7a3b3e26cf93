package io.goalmanager.execution;

import io.goalmanager.fol.Fol;
import io.goalmanager.fol.FolParseException;
import io.goalmanager.fol.Justification;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;
import io.goalmanager.goal.ActionStatus;

import java.util.Map;

/**
 * Conversions between the values scripts pass around (Java objects, FOL symbols, strings) and
 * the declared Java types of roles and locals, plus the canonical printing used by string
 * interpolation: predicates without spaces, numbers by {@code toString}, strings without quotes.
 */
public final class Values {
    private static final Map<Class<?>, Class<?>> BOXES = Map.of(
            int.class, Integer.class, long.class, Long.class, double.class, Double.class,
            float.class, Float.class, boolean.class, Boolean.class, short.class, Short.class,
            byte.class, Byte.class, char.class, Character.class);

    private Values() {
    }

    /** The wrapper class of a primitive type, or the type itself. */
    public static Class<?> boxed(Class<?> type) {
        Class<?> b = BOXES.get(type);
        return b == null ? type : b;
    }

    /**
     * Truth of a statement's value: anything but {@code false} ({@code docs/semantics.md#truth}); a
     * {@link Justification} is its truth value.
     */
    public static boolean truth(Object v) {
        if (v instanceof Justification) {
            return ((Justification) v).getValue();
        }
        return !Boolean.FALSE.equals(v);
    }

    /** The text of a value in interpolated strings and logs. */
    public static String print(Object v) {
        if (v == null) {
            return "null";
        }
        if (v instanceof String) {
            return (String) v;
        }
        if (v instanceof Term || v instanceof Variable) {
            return v.toString();
        }
        if (v instanceof Symbol) {
            Symbol s = (Symbol) v;
            return s.hasType() ? s.getName() + ":" + s.getType() : s.getName();
        }
        return v.toString();
    }

    /** A value as a FOL symbol, for substitution into predicates. */
    public static Symbol toSymbol(Object v) {
        if (v instanceof Symbol) {
            return (Symbol) v;
        }
        if (v instanceof String) {
            String s = (String) v;
            if (s.indexOf('(') > 0 && s.endsWith(")")) {
                try {
                    Symbol parsed = Fol.parse(s);
                    if (parsed instanceof Term) {
                        return parsed;
                    }
                } catch (FolParseException e) {
                    // not a term: a plain constant
                }
            }
            return new Symbol(s);
        }
        return new Symbol(print(v));
    }

    /**
     * Converts {@code v} to {@code type} (a role's or local's declared type).
     *
     * @throws ClassCastException when no conversion applies
     */
    public static Object convert(Object v, Class<?> type) {
        if (type == Object.class || v == null) {
            if (v == null && type.isPrimitive()) {
                throw new ClassCastException("null is not a " + type.getName());
            }
            return v;
        }
        Class<?> t = boxed(type);
        if (t.isInstance(v)) {
            return v;
        }
        if (t == String.class) {
            return print(v);
        }
        if (Number.class.isAssignableFrom(t)) {
            return toNumber(v, t);
        }
        if (t == Boolean.class) {
            String s = print(v);
            if (s.equalsIgnoreCase("true")) {
                return Boolean.TRUE;
            }
            if (s.equalsIgnoreCase("false")) {
                return Boolean.FALSE;
            }
            throw cannot(v, type);
        }
        if (t == Character.class) {
            String s = print(v);
            if (s.length() == 1) {
                return s.charAt(0);
            }
            throw cannot(v, type);
        }
        if (t == Variable.class) {
            String s = print(v);
            return new Variable(s);
        }
        if (Term.class.isAssignableFrom(t)) {
            Symbol s = v instanceof String ? parse((String) v) : toSymbol(v);
            if (s instanceof Term) {
                return t == Predicate.class ? Predicate.of((Term) s) : s;
            }
            if (!s.isVariable()) {
                return new Predicate(s.getName());
            }
            throw cannot(v, type);
        }
        if (t == Symbol.class) {
            return v instanceof String ? parse((String) v) : toSymbol(v);
        }
        if (t == Justification.class) {
            if (v instanceof Boolean) {
                return new Justification((Boolean) v);
            }
            if (v instanceof Term) {
                return Justification.ofFailure((Term) v); // a fail condition, as a catch gives it
            }
            throw cannot(v, type);
        }
        if (t == ActionStatus.class) {
            ActionStatus s = ActionStatus.byName(print(v));
            if (s != null) {
                return s;
            }
            throw cannot(v, type);
        }
        if (t.isEnum()) {
            for (Object c : t.getEnumConstants()) {
                if (((Enum<?>) c).name().equals(print(v))) {
                    return c;
                }
            }
        }
        throw cannot(v, type);
    }

    private static Symbol parse(String s) {
        try {
            return Fol.parse(s);
        } catch (FolParseException e) {
            return new Symbol(s);
        }
    }

    private static Object toNumber(Object v, Class<?> t) {
        Number n;
        if (v instanceof Number) {
            n = (Number) v;
        } else if (v instanceof Character) {
            n = (int) (Character) v;
        } else {
            String s = print(v).trim();
            try {
                if (t == Double.class || t == Float.class) {
                    n = Double.parseDouble(s);
                } else {
                    try {
                        n = Long.parseLong(s);
                    } catch (NumberFormatException e) {
                        double d = Double.parseDouble(s);
                        if (d != Math.rint(d)) {
                            throw new ClassCastException("'" + s + "' is not a whole number");
                        }
                        n = d;
                    }
                }
            } catch (NumberFormatException e) {
                throw new ClassCastException("'" + s + "' is not a number");
            }
        }
        if (t == Integer.class) {
            return n.intValue();
        }
        if (t == Long.class) {
            return n.longValue();
        }
        if (t == Double.class) {
            return n.doubleValue();
        }
        if (t == Float.class) {
            return n.floatValue();
        }
        if (t == Short.class) {
            return n.shortValue();
        }
        if (t == Byte.class) {
            return n.byteValue();
        }
        if (t == Number.class) {
            return n;
        }
        throw cannot(v, t);
    }

    private static ClassCastException cannot(Object v, Class<?> type) {
        return new ClassCastException("cannot convert " + print(v) + " (" + v.getClass().getSimpleName()
                + ") to " + type.getSimpleName());
    }
}
