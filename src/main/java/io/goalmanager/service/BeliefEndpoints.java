package io.goalmanager.service;

import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import io.goalmanager.belief.Belief;
import io.goalmanager.belief.BeliefException;
import io.goalmanager.fol.Predicate;
import io.goalmanager.state.ChangeCause;
import io.goalmanager.state.StateMachine;

import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;

/** {@code /beliefs}: query the state with variables, list the facts, assert and retract facts. */
final class BeliefEndpoints {
    private static final Set<String> CHANGE_FIELDS = Set.of("assert", "retract");
    /** Changes made over the API are recorded in the state history with this cause. */
    private static final ChangeCause CAUSE = new ChangeCause(0, "http");

    private final ServiceContext ctx;
    private final JsonViews views;

    BeliefEndpoints(ServiceContext ctx, JsonViews views) {
        this.ctx = ctx;
        this.views = views;
    }

    private StateMachine state() {
        return ctx.gm().getStateMachine();
    }

    /** {@code GET /beliefs?query=at(X,Y)} → {@code [{"X":"self","Y":"kitchen"}]}; a ground query gives {@code [{}]} or {@code []}. */
    void query(Request r, List<String> args) {
        String q = r.param("query");
        if (q == null || q.isBlank()) {
            throw ApiError.badRequest("query parameter \"query\" is required, e.g. /beliefs?query=at(X,Y)");
        }
        Predicate p = parse(q, "query");
        try {
            r.json(200, views.bindings(state().query(p)));
        } catch (BeliefException e) {
            // the belief's messages name the query already ("query halt(): ...")
            String m = String.valueOf(e.getMessage());
            throw ApiError.badRequest(m.startsWith("query ") ? m : "query " + q + ": " + m);
        }
    }

    /**
     * {@code GET /beliefs/facts}: every fact the belief holds, sorted; a 400 when they are more than
     * a query may answer (the belief's solutions bound), so that no request lists a million facts.
     */
    void facts(Request r, List<String> args) {
        Belief belief = state().getBelief();
        String refused = FactListing.refusal(belief, "the belief");
        if (refused != null) {
            throw ApiError.badRequest(refused + ": ask for some with /beliefs?query=, e.g. /beliefs?query=at(X,Y)");
        }
        ArrayNode a = ctx.json().createArrayNode();
        FactListing.addTo(belief, a);
        r.json(200, a);
    }

    /**
     * {@code POST /beliefs {"assert": "p(a)"}} or {@code {"retract": "p(a)"}} (a string or an array of
     * strings) → {@code {"changed": true}} when the belief changed. Every fact is checked before any
     * is applied, so a bad one changes nothing.
     */
    void change(Request r, List<String> args) throws IOException {
        ObjectNode body = r.jsonObject();
        JsonFields.only(body, CHANGE_FIELDS);
        boolean assertion = body.has("assert");
        if (assertion == body.has("retract")) {
            throw ApiError.badRequest("give exactly one of \"assert\" or \"retract\"");
        }
        String field = assertion ? "assert" : "retract";
        List<Predicate> facts = new ArrayList<>();
        for (String text : JsonFields.strings(body, field)) {
            Predicate p = parse(text, field);
            if (assertion && !p.isGround()) {
                throw ApiError.badRequest("field \"assert\": " + p + " has variables; only ground facts can be asserted");
            }
            facts.add(p);
        }
        boolean changed = false;
        try {
            for (Predicate p : facts) {
                changed |= assertion ? state().assertFact(p, CAUSE) : state().retractFact(p, CAUSE);
            }
        } catch (BeliefException e) {
            throw ApiError.badRequest(field + ": " + e.getMessage());
        }
        ObjectNode out = ctx.json().createObjectNode();
        out.put("changed", changed);
        r.json(200, out);
    }

    private static Predicate parse(String text, String what) {
        return Predicates.parse(text, what);
    }
}
