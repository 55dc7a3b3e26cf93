package io.goalmanager.service;

import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import io.goalmanager.GoalManagerImpl;
import io.goalmanager.fol.Predicate;
import io.goalmanager.goal.ExecutionType;
import io.goalmanager.goal.Goal;
import io.goalmanager.goal.GoalInfo;
import io.goalmanager.goal.GoalStatus;
import io.goalmanager.state.StateMachine;
import org.eclipse.jetty.http.HttpHeader;

import java.io.IOException;
import java.util.ArrayList;
import java.util.EnumSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;

/** {@code /goals}: submit, list, read (with long poll), cancel, suspend, resume, and the context tree. */
final class GoalEndpoints {
    private static final Set<String> SUBMIT_FIELDS = Set.of("goal", "type");

    private final ServiceContext ctx;
    private final JsonViews views;
    private final GoalWaiters waiters;
    // where a submitted goal's goal-thread wake-up goes: the end of the selector's pass (null: at once)
    private final java.util.concurrent.Executor wakeUps;

    GoalEndpoints(ServiceContext ctx, JsonViews views, GoalWaiters waiters) {
        this.ctx = ctx;
        this.views = views;
        this.waiters = waiters;
        this.wakeUps = ctx.executor() instanceof ServerThreads st ? st.atPassEnd : null;
    }

    private GoalManagerImpl gm() {
        return ctx.gm();
    }

    /**
     * {@code POST /goals {"goal": "at(self,kitchen)", "type": "ACT"}} → 201 {@code {"id", "status"}}.
     * With {@code ?wait=MS} the answer comes once the goal is terminal or MS passed, and is the whole
     * goal object: submit and long poll in one round trip.
     */
    void submit(Request r, List<String> args) throws IOException {
        long wait = Math.min(r.longParam("wait", 0), ctx.config().maxWaitMillis());
        SubmitBody common = SubmitBody.parse(r.body());
        String text;
        String typeText;
        if (common != null) {
            text = common.goal;
            typeText = common.type;
        } else {
            ObjectNode body = r.jsonObject();
            JsonFields.only(body, SUBMIT_FIELDS);
            text = JsonFields.requiredString(body, "goal");
            typeText = JsonFields.optionalString(body, "type");
        }
        ExecutionType type = ExecutionType.ACT;
        if (typeText != null) {
            try {
                type = ExecutionType.valueOf(typeText.trim().toUpperCase(Locale.ROOT));
            } catch (IllegalArgumentException e) {
                throw ApiError.badRequest("field \"type\" must be ACT or SIMULATE, got \"" + typeText + "\"");
            }
        }
        Predicate goal = Predicates.parse(text, "field \"goal\"");
        long id;
        try {
            id = wakeUps == null ? gm().submitGoal(goal, type) : gm().submitGoal(goal, type, wakeUps);
        } catch (IllegalStateException e) {
            throw new ApiError(503, "the goal manager is stopping: " + e.getMessage());
        }
        r.goal(id);
        r.addResponseHeader(HttpHeader.LOCATION, "/goals/" + id);
        if (wait > 0) {
            answerWhenDone(r, gm().getGoal(id), wait, 201);
            return;
        }
        r.jsonBytes(201, views.submitted(id, gm().getGoalStatus(id)));
    }

    /** {@code GET /goals[?status=ACTIVE,PENDING][&limit=N]}: every goal (or the last N) in submission order. */
    void list(Request r, List<String> args) {
        Set<GoalStatus> wanted = statuses(r.param("status"));
        long limit = r.longParam("limit", Long.MAX_VALUE);
        List<GoalInfo> picked = new ArrayList<>();
        for (GoalInfo g : gm().getGoals()) {
            if (wanted == null || wanted.contains(g.status())) {
                picked.add(g);
            }
        }
        ArrayNode a = ctx.json().createArrayNode();
        for (GoalInfo g : picked.subList((int) Math.max(0, picked.size() - Math.min(limit, picked.size())), picked.size())) {
            a.add(views.goal(g));
        }
        r.json(200, a);
    }

    private static Set<GoalStatus> statuses(String param) {
        if (param == null || param.isBlank()) {
            return null;
        }
        Set<GoalStatus> out = EnumSet.noneOf(GoalStatus.class);
        for (String s : param.split(",")) {
            try {
                out.add(GoalStatus.valueOf(s.trim().toUpperCase(Locale.ROOT)));
            } catch (IllegalArgumentException e) {
                throw ApiError.badRequest("unknown goal status '" + s.trim() + "' in status=");
            }
        }
        return out;
    }

    /** {@code GET /goals/{id}[?wait=MS]}: the goal; with wait, once it is terminal or MS passed. */
    void get(Request r, List<String> args) {
        Goal g = goal(r, args.get(0));
        long wait = Math.min(r.longParam("wait", 0), ctx.config().maxWaitMillis());
        answerWhenDone(r, g, wait, 200);
    }

    /** Answers now, or (with a wait and a goal still running) parks the request: it never blocks its thread. */
    private void answerWhenDone(Request r, Goal g, long wait, int status) {
        if (wait <= 0 || g.getStatus().isTerminated()) {
            if (g.getType() == ExecutionType.ACT) {
                r.jsonBytes(status, views.goalBytes(g.info()));
            } else {
                r.json(status, detail(g));
            }
            return;
        }
        // parked without a thread; answered by the goal's end or the timer
        r.keepOpen();
        boolean act = g.getType() == ExecutionType.ACT;
        waiters.await(g.getId(), wait, () -> g.getStatus().isTerminated(), ended -> {
            if (act) {
                // the goal object, as detail(g) makes it for an ACT goal
                r.jsonBytes(status, views.goalBytes(ended != null ? ended : g.info()));
            } else if (ended == null) {
                r.json(status, detail(g));
            } else if (!ctx.dispatch(() -> r.json(status, detail(g)))) {
                // a simulated goal's facts are read and sorted on a server thread, not on the goal's
                r.error(new ApiError(503, "the service is stopping", java.util.Map.of("Connection", "close")));
            }
        });
    }

    /**
     * The goal object, plus the facts of the simulated state once a SIMULATE goal has ended, or
     * {@code simulatedStateForgotten} once the goal released it (too many simulated goals ended since).
     */
    private ObjectNode detail(Goal g) {
        GoalInfo info = g.info();
        ObjectNode n = views.goal(info);
        if (g.getType() == ExecutionType.SIMULATE && info.status().isTerminated()) {
            // read once: the goal may release it meanwhile (the state itself stays readable)
            StateMachine sim = g.getState();
            if (sim == null) {
                n.put("simulatedStateForgotten", true);
                return n;
            }
            String refused = FactListing.refusal(sim.getBelief(), "the simulated state");
            if (refused != null) {
                n.put("simulatedFactsOmitted", refused);
            } else {
                FactListing.addTo(sim.getBelief(), n.putArray("simulatedFacts"));
            }
        }
        return n;
    }

    /** {@code POST /goals/{id}/cancel|suspend|resume}: 200 with the goal, 409 when it has already ended. */
    void control(Request r, List<String> args, String what) {
        Goal g = goal(r, args.get(0));
        long id = g.getId();
        r.tagThread(); // the goal layer's lines about this change carry the goal
        GoalStatus before = g.getStatus();
        if (before.isTerminated()) {
            throw ApiError.conflict("goal " + id + " has already ended: " + before);
        }
        boolean ok = switch (what) {
            case "cancel" -> gm().cancelGoal(id);
            case "suspend" -> gm().suspendGoal(id);
            case "resume" -> gm().resumeGoal(id);
            default -> throw new IllegalArgumentException(what);
        };
        if (!ok) {
            throw ApiError.conflict("goal " + id + " has already ended: " + g.getStatus());
        }
        long wait = "cancel".equals(what) ? Math.min(r.longParam("wait", 0), ctx.config().maxWaitMillis()) : 0;
        answerWhenDone(r, g, wait, 200);
    }

    /** {@code GET /goals/{id}/context}: the tree of actions the goal ran, with their statuses. */
    void context(Request r, List<String> args) {
        Goal g = goal(r, args.get(0));
        long depth = Math.min(r.longParam("depth", JsonViews.MAX_CONTEXT_DEPTH), JsonViews.MAX_CONTEXT_DEPTH);
        ObjectNode n = views.context(g.getContextTree(), (int) depth);
        n.put("goalId", g.getId());
        n.put("goalStatus", g.getStatus().name());
        r.json(200, n);
    }

    private Goal goal(Request r, String idText) {
        long id;
        try {
            id = Long.parseLong(idText);
        } catch (NumberFormatException e) {
            throw ApiError.notFound("no goal '" + idText + "': goal ids are whole numbers");
        }
        Goal g = gm().getGoal(id);
        if (g == null) {
            throw ApiError.notFound("no goal " + id);
        }
        r.goal(id);
        return g;
    }
}
