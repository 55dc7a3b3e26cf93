package io.goalmanager.service;

import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.core.util.ByteArrayBuilder;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import io.goalmanager.asl.ValueText;
import io.goalmanager.asl.ast.ConditionAtom;
import io.goalmanager.asl.ast.ConditionClause;
import io.goalmanager.asl.ast.EffectSpec;
import io.goalmanager.asl.ast.Role;
import io.goalmanager.db.ActionEntry;
import io.goalmanager.execution.ContextRecord;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;
import io.goalmanager.goal.GoalInfo;
import io.goalmanager.goal.GoalStatus;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;

/** The JSON shapes of the API: goals, context trees, actions and bindings (docs/service.md). */
final class JsonViews {
    /** Nesting kept when writing a context tree; deeper nodes are cut (recursive scripts nest 1000 deep). */
    static final int MAX_CONTEXT_DEPTH = 200;

    private final ObjectMapper json;

    JsonViews(ObjectMapper json) {
        this.json = json;
    }

    /** {@code {"id","goal","actor","type","status","actionStatus","failCondition","submitted","started","ended"}}; times in epoch ms, null until they happen. */
    ObjectNode goal(GoalInfo g) {
        ObjectNode n = json.createObjectNode();
        n.put("id", g.id());
        n.put("goal", g.goal());
        n.put("actor", g.actor());
        n.put("type", g.type().name());
        n.put("status", g.status().name());
        n.put("actionStatus", g.actionStatus().name());
        n.put("failCondition", g.failCondition());
        time(n, "submitted", g.submitted());
        time(n, "started", g.started());
        time(n, "ended", g.ended());
        if (g.plan() != null && !g.plan().isEmpty()) {
            // the steps of the goal's current plan, when the planner made one (docs/planning.md)
            com.fasterxml.jackson.databind.node.ArrayNode plan = n.putArray("plan");
            g.plan().forEach(plan::add);
        }
        return n;
    }

    /**
     * The same goal object as {@link #goal} as bytes, written straight from the snapshot without a tree
     * (the answers of submit, read and long poll: the service's hot path). Same fields, order and values.
     */
    byte[] goalBytes(GoalInfo g) {
        byte[] plain = PlainGoalJson.write(g);
        if (plain != null) {
            return plain;
        }
        ByteArrayBuilder out = new ByteArrayBuilder(256);
        try (JsonGenerator w = json.getFactory().createGenerator(out)) {
            w.writeStartObject();
            w.writeNumberField("id", g.id());
            w.writeStringField("goal", g.goal());
            w.writeStringField("actor", g.actor());
            w.writeStringField("type", g.type().name());
            w.writeStringField("status", g.status().name());
            w.writeStringField("actionStatus", g.actionStatus().name());
            w.writeStringField("failCondition", g.failCondition());
            time(w, "submitted", g.submitted());
            time(w, "started", g.started());
            time(w, "ended", g.ended());
            if (g.plan() != null && !g.plan().isEmpty()) {
                w.writeArrayFieldStart("plan");
                for (String step : g.plan()) {
                    w.writeString(step);
                }
                w.writeEndArray();
            }
            w.writeEndObject();
        } catch (IOException e) {
            throw new UncheckedIOException("writing a goal object", e); // not for a byte array
        }
        return out.toByteArray();
    }

    /** {@code {"id":7,"status":"PENDING"}}: the answer of {@code POST /goals}. */
    byte[] submitted(long id, GoalStatus status) {
        return PlainGoalJson.submitted(id, status.name());
    }

    private static void time(JsonGenerator w, String field, long millis) throws IOException {
        if (millis > 0) {
            w.writeNumberField(field, millis);
        } else {
            w.writeNullField(field);
        }
    }

    private static void time(ObjectNode n, String field, long millis) {
        if (millis > 0) {
            n.put(field, millis);
        } else {
            n.putNull(field);
        }
    }

    /** One node of a goal's context tree and, up to {@code depth} levels, its children. */
    ObjectNode context(ContextRecord r, int depth) {
        ObjectNode n = json.createObjectNode();
        n.put("kind", r.getKind().name());
        n.put("text", r.getText());
        n.put("status", r.getStatus().name());
        Term fc = r.getFailCondition();
        n.put("failCondition", fc == null ? null : fc.toString());
        time(n, "started", r.getStarted());
        time(n, "ended", r.getEnded());
        int dropped = r.getDroppedChildren();
        if (dropped > 0) {
            n.put("droppedChildren", dropped); // older children of long loops are not kept
        }
        List<ContextRecord> children = r.getChildren();
        if (depth <= 0 && !children.isEmpty()) {
            n.put("truncated", true);
            n.putArray("children");
            return n;
        }
        ArrayNode a = n.putArray("children");
        for (ContextRecord c : children) {
            a.add(context(c, depth - 1));
        }
        return n;
    }

    /** {@code {"name","signature","roles","conditions","effects","source"}} and the other settings of the entry. */
    ObjectNode action(ActionEntry e) {
        ObjectNode n = json.createObjectNode();
        n.put("name", e.getName());
        n.put("signature", e.getSignature());
        ArrayNode roles = n.putArray("roles");
        for (Role r : e.getInputs()) {
            roles.add(role(r, "input"));
        }
        for (Role r : e.getReturns()) {
            roles.add(role(r, "return"));
        }
        ArrayNode conds = n.putArray("conditions");
        for (ConditionClause c : e.getConditions()) {
            ObjectNode cn = conds.addObject();
            cn.put("kind", c.kind().name());
            ArrayNode opts = cn.putArray("options");
            for (ConditionAtom a : c.options()) {
                opts.addObject().put("predicate", a.predicate().toString()).put("observability", a.observability().name());
            }
        }
        ArrayNode effects = n.putArray("effects");
        for (EffectSpec s : e.getEffects()) {
            effects.addObject().put("type", s.type().name()).put("predicate", s.predicate().toString())
                    .put("observability", s.observability().name()).put("sideEffect", s.sideEffect());
        }
        n.put("source", e.getSource());
        n.put("primitive", e.isPrimitive());
        n.put("agent", e.getAgent());
        n.put("description", e.getDescription());
        n.put("benefit", e.getBenefit());
        n.put("cost", e.getCost());
        n.put("timeout", e.getTimeout());
        ArrayNode locks = n.putArray("locks");
        e.getLocks().forEach(locks::add);
        ArrayNode observes = n.putArray("observes");
        for (Predicate p : e.getObserves()) {
            observes.add(p.toString());
        }
        return n;
    }

    private ObjectNode role(Role r, String direction) {
        ObjectNode n = json.createObjectNode();
        n.put("name", r.name());
        n.put("type", r.type().toString());
        n.put("semanticType", r.semanticType());
        n.put("default", r.hasDefault() ? ValueText.of(r.defaultValue(), false) : null);
        n.put("direction", direction);
        return n;
    }

    /**
     * Belief bindings as JSON objects: each variable by its name as written without the {@code ?} or
     * {@code !} prefix, each value in canonical text.
     */
    ArrayNode bindings(List<Map<Variable, Symbol>> solutions) {
        ArrayNode a = json.createArrayNode();
        for (Map<Variable, Symbol> m : solutions) {
            ObjectNode o = a.addObject();
            List<Map.Entry<Variable, Symbol>> entries = new ArrayList<>(m.entrySet());
            entries.sort(Map.Entry.comparingByKey(java.util.Comparator.comparing(Symbol::getName)));
            for (Map.Entry<Variable, Symbol> en : entries) {
                o.put(bareName(en.getKey()), en.getValue().toString());
            }
        }
        return a;
    }

    static String bareName(Variable v) {
        String n = v.getName();
        return n.startsWith("?") || n.startsWith("!") ? n.substring(1) : n;
    }
}
