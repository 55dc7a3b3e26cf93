package io.goalmanager.remote;

import io.goalmanager.fol.Fol;
import io.goalmanager.fol.FolParseException;
import io.goalmanager.fol.Symbol;
import io.goalmanager.remote.proto.Value;
import io.goalmanager.remote.proto.ValueEntry;
import io.goalmanager.remote.proto.ValueList;
import io.goalmanager.remote.proto.ValueMap;

import java.util.ArrayList;
import java.util.Collection;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Values on the wire ({@code Value} of the contract) and in Java: strings, whole and real numbers,
 * booleans, FOL symbols and terms (as canonical text), lists, maps and null. Nothing else crosses
 * a process boundary: a Java object of another class is refused with a clear message rather than
 * sent as something the other side cannot rebuild.
 */
final class WireValues {
    private static final Value NULL = Value.getDefaultInstance();

    private WireValues() {
    }

    /**
     * The wire form of {@code v}.
     *
     * @throws IllegalArgumentException for a value of a class that has no wire form
     */
    static Value encode(Object v) {
        if (v == null) {
            return NULL;
        }
        if (v instanceof String) {
            return Value.newBuilder().setText((String) v).build();
        }
        if (v instanceof Symbol) {
            return Value.newBuilder().setTerm(v.toString()).build();
        }
        if (v instanceof Boolean) {
            return Value.newBuilder().setBoolean((Boolean) v).build();
        }
        if (v instanceof Double || v instanceof Float) {
            return Value.newBuilder().setReal(((Number) v).doubleValue()).build();
        }
        if (v instanceof Long || v instanceof Integer || v instanceof Short || v instanceof Byte) {
            return Value.newBuilder().setInteger(((Number) v).longValue()).build();
        }
        if (v instanceof Number) {
            Number n = (Number) v;
            double d = n.doubleValue();
            return d == Math.rint(d) && Math.abs(d) < 0x1p62 ? Value.newBuilder().setInteger(n.longValue()).build()
                    : Value.newBuilder().setReal(d).build();
        }
        if (v instanceof Character || v instanceof Enum) {
            return Value.newBuilder().setText(v instanceof Enum ? ((Enum<?>) v).name() : v.toString()).build();
        }
        if (v instanceof Collection || v instanceof Object[]) {
            ValueList.Builder l = ValueList.newBuilder();
            for (Object o : v instanceof Object[] ? List.of((Object[]) v) : (Collection<?>) v) {
                l.addItems(encode(o));
            }
            return Value.newBuilder().setList(l).build();
        }
        if (v instanceof Map) {
            ValueMap.Builder m = ValueMap.newBuilder();
            for (Map.Entry<?, ?> e : ((Map<?, ?>) v).entrySet()) {
                m.addEntries(ValueEntry.newBuilder().setKey(encode(e.getKey())).setValue(encode(e.getValue())));
            }
            return Value.newBuilder().setMap(m).build();
        }
        throw new IllegalArgumentException("a " + v.getClass().getName() + " cannot be sent to another process"
                + " (values are strings, numbers, booleans, FOL terms, lists and maps)");
    }

    /**
     * The Java value of {@code v}: String, Integer (Long beyond int), Double, Boolean, a FOL
     * {@link Symbol} (Term, Predicate, Variable), ArrayList, LinkedHashMap, or null.
     *
     * @throws IllegalArgumentException for a term whose text does not parse
     */
    static Object decode(Value v) {
        switch (v.getKindCase()) {
            case TEXT:
                return v.getText();
            case INTEGER: {
                long n = v.getInteger();
                if (n == (int) n) {
                    return (int) n; // not in a ?: with a Long, which would widen it to a Long
                }
                return n;
            }
            case REAL:
                return v.getReal();
            case BOOLEAN:
                return v.getBoolean();
            case TERM:
                return term(v.getTerm());
            case LIST: {
                List<Object> out = new ArrayList<>(v.getList().getItemsCount());
                for (Value item : v.getList().getItemsList()) {
                    out.add(decode(item));
                }
                return out;
            }
            case MAP: {
                Map<Object, Object> out = new LinkedHashMap<>();
                for (ValueEntry e : v.getMap().getEntriesList()) {
                    out.put(decode(e.getKey()), decode(e.getValue()));
                }
                return out;
            }
            default:
                return null;
        }
    }

    /** Parses the text of a term value. */
    static Symbol term(String text) {
        try {
            return Fol.parse(text);
        } catch (FolParseException e) {
            throw new IllegalArgumentException("term value \"" + text + "\" does not parse: " + e.getMessage(), e);
        }
    }
}
