package io.goalmanager.planner;

import java.util.HashMap;
import java.util.HashSet;
import java.util.Locale;
import java.util.Map;
import java.util.Set;

/**
 * PDDL names for the Goal Manager's symbols, one namespace for everything in a translation:
 * lower case (PDDL is case-insensitive, FOL is not), letters, digits, {@code _} and {@code -},
 * starting with a letter, never a PDDL keyword, unique ({@code kitchen}, {@code Kitchen} become
 * {@code kitchen}, {@code kitchen_2}). One instance per translation; not thread-safe.
 */
final class PddlNames {
    private static final Set<String> RESERVED = Set.of("define", "domain", "problem", "requirements", "types",
            "constants", "predicates", "functions", "action", "parameters", "precondition", "effect", "and", "or",
            "not", "imply", "exists", "forall", "when", "either", "object", "number", "objects", "init", "goal",
            "metric", "minimize", "maximize", "increase", "decrease", "assign", "at", "over", "start", "end", "all",
            "durative-action", "duration", "condition", "derived", "constraints", "preference", "total-cost",
            "total-time", "always", "sometime", "within");

    private final Map<Object, String> byKey = new HashMap<>();
    private final Set<String> taken = new HashSet<>();

    /** Takes {@code name} for {@code key} as it is (the translation's own fixed names). */
    void reserve(Object key, String name) {
        taken.add(name);
        byKey.put(key, name);
    }

    /** The name of {@code key}, made from {@code hint} the first time. */
    String name(Object key, String hint) {
        String n = byKey.get(key);
        if (n != null) {
            return n;
        }
        String base = sanitize(hint);
        if (RESERVED.contains(base)) {
            base = "gm_" + base; // at -> gm_at: PDDL4J's lexer takes at, over, start... as keywords
        }
        n = base;
        for (int i = 2; taken.contains(n) || RESERVED.contains(n); i++) {
            n = base + "_" + i;
        }
        taken.add(n);
        byKey.put(key, n);
        return n;
    }

    static String sanitize(String hint) {
        StringBuilder sb = new StringBuilder(hint.length() + 1);
        for (char c : hint.toLowerCase(Locale.ROOT).toCharArray()) {
            sb.append((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ? c : '_');
        }
        // trim the underscores that brackets and commas leave at the end: cup(red) -> cup_red
        while (sb.length() > 1 && sb.charAt(sb.length() - 1) == '_') {
            sb.setLength(sb.length() - 1);
        }
        if (sb.length() == 0 || sb.charAt(0) < 'a' || sb.charAt(0) > 'z') {
            sb.insert(0, sb.length() > 0 && sb.charAt(0) >= '0' && sb.charAt(0) <= '9' ? "n" : "c");
        }
        return sb.toString();
    }
}
