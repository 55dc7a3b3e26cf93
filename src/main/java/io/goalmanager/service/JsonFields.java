package io.goalmanager.service;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;

import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;
import java.util.Set;

/** Checks of request bodies that give the client a precise 400: which field, what was expected, what came. */
final class JsonFields {
    private JsonFields() {
    }

    /** 400 when the object has a field not in {@code allowed}. */
    static void only(ObjectNode body, Set<String> allowed) {
        Iterator<String> names = body.fieldNames();
        while (names.hasNext()) {
            String f = names.next();
            if (!allowed.contains(f)) {
                throw ApiError.badRequest("unknown field \"" + f + "\" (allowed: " + String.join(", ", sorted(allowed)) + ")");
            }
        }
    }

    private static List<String> sorted(Set<String> s) {
        List<String> l = new ArrayList<>(s);
        l.sort(null);
        return l;
    }

    /** The string value of a required field. */
    static String requiredString(ObjectNode body, String field) {
        JsonNode n = body.get(field);
        if (n == null) {
            throw ApiError.badRequest("missing field \"" + field + "\"");
        }
        return string(n, field);
    }

    /** The string value of an optional field, or null. */
    static String optionalString(ObjectNode body, String field) {
        JsonNode n = body.get(field);
        return n == null || n.isNull() ? null : string(n, field);
    }

    private static String string(JsonNode n, String field) {
        if (!n.isTextual()) {
            throw ApiError.badRequest("field \"" + field + "\" must be a string, got " + Request.kind(n));
        }
        return n.textValue();
    }

    /** A field holding one string or an array of strings. */
    static List<String> strings(ObjectNode body, String field) {
        JsonNode n = body.get(field);
        List<String> out = new ArrayList<>();
        if (n.isTextual()) {
            out.add(n.textValue());
            return out;
        }
        if (!n.isArray()) {
            throw ApiError.badRequest("field \"" + field + "\" must be a string or an array of strings, got " + Request.kind(n));
        }
        for (int i = 0; i < n.size(); i++) {
            JsonNode e = n.get(i);
            if (!e.isTextual()) {
                throw ApiError.badRequest("field \"" + field + "\"[" + i + "] must be a string, got " + Request.kind(e));
            }
            out.add(e.textValue());
        }
        return out;
    }
}
