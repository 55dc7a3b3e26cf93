package io.goalmanager.execution;

import io.goalmanager.action.Values;

import java.util.Collections;
import java.util.Map;
import java.util.TreeMap;

/** The variables of a running action that hold a value, as text, for its context record. */
final class BoundVariables {
    /** Longer values are cut: a record is for reading, not for carrying data. */
    static final int MAX_TEXT = 200;

    private BoundVariables() {
    }

    static Map<String, String> of(ActionContext ctx) {
        Map<String, String> out = new TreeMap<>();
        for (Map.Entry<String, Integer> e : ctx.code.slotIndex.entrySet()) {
            Object v = ctx.slots[e.getValue()];
            if (v == null || e.getKey().equals("?actor")) {
                continue;
            }
            String text = Values.print(v);
            if (text.length() > MAX_TEXT) {
                text = text.substring(0, MAX_TEXT - 3) + "...";
            }
            out.put(e.getKey(), text);
        }
        return out.isEmpty() ? Map.of() : Collections.unmodifiableMap(out);
    }
}
