package io.goalmanager.service;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.node.ObjectNode;
import io.goalmanager.execution.ActionInterpreter;
import io.goalmanager.execution.ContextRecord;
import io.goalmanager.execution.ExecutionListener;
import io.goalmanager.goal.GoalInfo;
import io.goalmanager.state.ChangeCause;
import io.goalmanager.state.StateChange;
import io.goalmanager.state.StateListener;
import org.apache.logging.log4j.LogManager;
import org.apache.logging.log4j.Logger;
import org.eclipse.jetty.util.thread.Scheduler;

import java.nio.charset.StandardCharsets;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;

/**
 * {@code GET /events}: a server-sent event stream of goal status changes, action starts and ends, and
 * belief changes. Publishing runs on the threads that make the changes (goal threads), so it only
 * formats the event and puts it in each subscriber's bounded queue; the server's threads write the
 * queues out without blocking. A subscriber that falls a whole queue behind is disconnected, so a
 * slow client never holds back goals or other subscribers, and an idle one holds no thread.
 */
final class EventHub implements ExecutionListener, StateListener {
    /** The event types, as in the {@code event:} line and the {@code "type"} field. */
    static final List<String> TYPES = List.of("goal", "actionStarted", "actionEnded", "belief");
    /** How often writes that clients do not take are looked for. */
    private static final long WATCH_MILLIS = 250;

    private static final Logger LOG = LogManager.getLogger(EventHub.class);
    private static final byte[] HEARTBEAT = ": keep-alive\n\n".getBytes(StandardCharsets.US_ASCII);

    private final ServiceContext ctx;
    private final JsonViews views;
    private final CopyOnWriteArrayList<Subscriber> subscribers = new CopyOnWriteArrayList<>();
    /** Subscribers dropped from publishing whose streams have not ended yet (an overflow still to write). */
    private final Set<Subscriber> stalled = java.util.concurrent.ConcurrentHashMap.newKeySet();
    private final AtomicLong ids = new AtomicLong();
    private volatile Scheduler.Task heartbeat;
    private volatile Scheduler.Task watchdog;
    private volatile boolean closed;

    EventHub(ServiceContext ctx, JsonViews views) {
        this.ctx = ctx;
        this.views = views;
    }

    /** Starts the heartbeat and the watchdog (the scheduler runs once the server has started). */
    void start() {
        heartbeat = later(this::heartbeat, ctx.config().heartbeatMillis());
        watchdog = later(this::watch, WATCH_MILLIS);
    }

    /** Schedules a task; null once the scheduler has stopped (the service is gone). */
    private Scheduler.Task later(Runnable task, long millis) {
        try {
            return ctx.scheduler().schedule(task, millis, TimeUnit.MILLISECONDS);
        } catch (RuntimeException e) {
            return null;
        }
    }

    /** Number of connected subscribers. */
    int subscriberCount() {
        return subscribers.size();
    }

    // ------------------------------------------------------------------ publishing (any thread, quick)

    void goalChanged(GoalInfo g) {
        if (!subscribers.isEmpty()) {
            // nested: the goal object has a "type" (ACT or SIMULATE) of its own
            publish("goal", () -> ctx.json().createObjectNode().set("goal", views.goal(g)));
        }
    }

    @Override
    public void actionStarted(ActionInterpreter interpreter, ContextRecord action) {
        if (!subscribers.isEmpty()) {
            publish("actionStarted", () -> action(interpreter, action));
        }
    }

    @Override
    public void actionEnded(ActionInterpreter interpreter, ContextRecord action) {
        if (!subscribers.isEmpty()) {
            publish("actionEnded", () -> action(interpreter, action));
        }
    }

    @Override
    public void stateChanged(StateChange c) {
        if (!subscribers.isEmpty()) {
            publish("belief", () -> belief(c));
        }
    }

    private ObjectNode belief(StateChange c) {
        ObjectNode n = ctx.json().createObjectNode();
        n.put("change", c.getKind() == StateChange.Kind.ASSERT ? "assert" : "retract");
        n.put("fact", c.getFact().toString());
        n.put("sequence", c.getSequence());
        ChangeCause cause = c.getCause();
        if (cause.getGoalId() > 0) {
            n.put("goalId", cause.getGoalId());
        } else {
            n.putNull("goalId");
        }
        n.put("source", cause.getSource());
        n.put("time", c.getTimeMillis());
        return n;
    }

    private ObjectNode action(ActionInterpreter interpreter, ContextRecord r) {
        ObjectNode n = ctx.json().createObjectNode();
        n.put("goalId", interpreter.getGoalId());
        n.put("action", r.getText());
        n.put("kind", r.getKind().name());
        n.put("status", r.getStatus().name());
        n.put("failCondition", r.getFailCondition() == null ? null : r.getFailCondition().toString());
        n.put("simulated", interpreter.isSimulation());
        n.put("time", r.getEnded() > 0 ? r.getEnded() : r.getStarted());
        return n;
    }

    private void publish(String type, java.util.function.Supplier<ObjectNode> body) {
        try {
            byte[] frame = frame(type, body.get());
            for (Subscriber s : subscribers) {
                if (s.wants(type)) {
                    s.offer(frame);
                }
            }
        } catch (RuntimeException e) {
            // runs on a goal thread: a fault here must never fail the goal
            LOG.warn("cannot publish a {} event", type, e);
        }
    }

    /** One SSE event: {@code id}, {@code event} and one {@code data} line of JSON with a "type" field first. */
    private byte[] frame(String type, ObjectNode body) {
        ObjectNode n = ctx.json().createObjectNode().put("type", type);
        n.setAll(body);
        String data;
        try {
            data = ctx.json().writeValueAsString(n); // one line: JSON strings escape newlines
        } catch (JsonProcessingException e) {
            throw new IllegalStateException(e);
        }
        return ("id: " + ids.incrementAndGet() + "\nevent: " + type + "\ndata: " + data + "\n\n")
                .getBytes(StandardCharsets.UTF_8);
    }

    private void heartbeat() {
        if (closed) {
            return;
        }
        for (Subscriber s : subscribers) {
            s.offer(HEARTBEAT); // also finds clients that went away: the write fails
        }
        heartbeat = later(this::heartbeat, ctx.config().heartbeatMillis());
    }

    /** Closes the connections of subscribers whose writes have waited too long (dropped ones included). */
    private void watch() {
        if (closed && stalled.isEmpty() && subscribers.isEmpty()) {
            return;
        }
        long now = System.nanoTime();
        for (Subscriber s : subscribers) {
            s.checkStalled(now);
        }
        for (Subscriber s : stalled) {
            s.checkStalled(now);
        }
        watchdog = later(this::watch, WATCH_MILLIS);
    }

    // ------------------------------------------------------------------ subscribing

    /** Answers {@code GET /events[?types=goal,belief]} with a stream that stays open. */
    void subscribe(Request r) {
        if (closed) {
            throw new ApiError(503, "the service is stopping");
        }
        Set<String> types = parseTypes(r.param("types"));
        if (subscribers.size() >= ctx.config().maxEventSubscribers()) {
            throw new ApiError(503, "too many event subscribers (at most " + ctx.config().maxEventSubscribers() + ")");
        }
        if (!r.startStream()) {
            return;
        }
        r.keepOpen();
        Subscriber s = new Subscriber(this, ctx, r, types);
        subscribers.add(s);
        ObjectNode hello = ctx.json().createObjectNode().put("agent", ctx.gm().getAgentName());
        com.fasterxml.jackson.databind.node.ArrayNode sent = hello.putArray("types");
        (types == null ? TYPES : types).forEach(sent::add);
        s.enqueue(frame("hello", hello));
        s.start();
    }

    private static Set<String> parseTypes(String param) {
        if (param == null || param.isBlank()) {
            return null;
        }
        Set<String> out = new LinkedHashSet<>();
        for (String t : param.split(",")) {
            String tt = t.trim();
            if (tt.isEmpty()) {
                continue;
            }
            if (!TYPES.contains(tt)) {
                throw ApiError.badRequest("unknown event type '" + tt + "' in types (known: " + String.join(", ", TYPES) + ")");
            }
            out.add(tt);
        }
        return out.isEmpty() ? null : out;
    }

    /**
     * Takes a subscriber off the publishing list (it overflowed, or its stream ended). One that still
     * has its {@code overflow} event to write stays watched until its stream ends.
     */
    void remove(Subscriber s) {
        if (subscribers.remove(s) && !s.isEnded()) {
            stalled.add(s);
        } else if (s.isEnded()) {
            stalled.remove(s);
        }
    }

    /** Ends every stream with a last {@code shutdown} event. */
    void close() {
        closed = true;
        Scheduler.Task h = heartbeat;
        if (h != null) {
            h.cancel();
        }
        ObjectNode n = ctx.json().createObjectNode().put("message", "the service is stopping");
        byte[] last = frame("shutdown", n);
        for (Subscriber s : subscribers) {
            s.finish(last);
        }
    }

    /** Closes streams that {@link #close()} could not end in time (their clients do not read). */
    void abort() {
        for (Subscriber s : subscribers) {
            s.close(new java.io.IOException("the service stopped"));
        }
        for (Subscriber s : stalled) {
            s.close(new java.io.IOException("the service stopped"));
        }
        Scheduler.Task w = watchdog;
        if (w != null) {
            w.cancel();
        }
    }

    byte[] overflowFrame() {
        ObjectNode n = ctx.json().createObjectNode().put("message", "more than " + ctx.config().eventQueueCapacity()
                + " events or " + ctx.config().eventQueueBytes() + " bytes were waiting for this client: disconnected");
        return frame("overflow", n);
    }

    static Logger log() {
        return LOG;
    }
}
