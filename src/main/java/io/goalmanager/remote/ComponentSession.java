package io.goalmanager.remote;

import io.goalmanager.action.ActionStatus;
import io.goalmanager.action.Values;
import io.goalmanager.db.ActionDatabase;
import io.goalmanager.db.PrimitiveEntry;
import io.goalmanager.execution.ActionFailure;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.remote.proto.ActionSpec;
import io.goalmanager.remote.proto.CancelCall;
import io.goalmanager.remote.proto.ComponentMessage;
import io.goalmanager.remote.proto.Hello;
import io.goalmanager.remote.proto.Invoke;
import io.goalmanager.remote.proto.ManagerMessage;
import io.goalmanager.remote.proto.ResumeCall;
import io.goalmanager.remote.proto.SuspendCall;
import io.goalmanager.remote.proto.Welcome;
import io.grpc.Status;
import io.grpc.stub.StreamObserver;
import org.apache.logging.log4j.LogManager;
import org.apache.logging.log4j.Logger;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.atomic.AtomicLong;
import java.util.regex.Pattern;

/**
 * One attached component: its stream, the primitives it put into the Action Database, and its
 * calls in flight. When the stream ends (detach, crash, network partition noticed by the
 * keep-alive pings, or a newer stream of the same component), its primitives leave the database
 * and every call in flight fails with {@code componentLost(NAME)}.
 */
final class ComponentSession implements StreamObserver<ComponentMessage> {
    /** The version of the contract this Goal Manager speaks. */
    static final int PROTOCOL = 1;
    private static final Logger LOG = LogManager.getLogger(ComponentSession.class);
    private static final Pattern AGENT = Pattern.compile("[A-Za-z_][A-Za-z0-9_]*");

    private final RemoteServer server;
    private final ActionDatabase db;
    private final StreamObserver<ManagerMessage> out;
    private final String peer;
    private final Map<Long, RemoteCall> pending = new ConcurrentHashMap<>();
    private final AtomicLong callIds = new AtomicLong();
    private final List<PrimitiveEntry> entries = new ArrayList<>();
    private String name;
    private String agent;
    private volatile boolean attached;
    private volatile boolean closed;
    private volatile ActionFailure lost;

    ComponentSession(RemoteServer server, ActionDatabase db, StreamObserver<ManagerMessage> out, String peer) {
        this.server = server;
        this.db = db;
        this.out = out;
        this.peer = peer;
    }

    /** The component's name ({@code Hello.component}), null before its Hello. */
    String name() {
        return name;
    }

    /** The agent its primitives belong to, or null. */
    String agent() {
        return agent;
    }

    /** {@code NAME} or {@code NAME@agent:AGENT}: one component at a time per key. */
    String key() {
        return agent == null ? name : name + "@agent:" + agent;
    }

    String peer() {
        return peer;
    }

    int actionCount() {
        synchronized (entries) {
            return entries.size();
        }
    }

    int callsInFlight() {
        return pending.size();
    }

    // ------------------------------------------------------------------ from the component

    @Override
    public void onNext(ComponentMessage m) {
        if (closed) {
            return;
        }
        switch (m.getKindCase()) {
            case HELLO:
                if (attached || name != null) {
                    refuse(Status.INVALID_ARGUMENT.withDescription("a second Hello on the same stream"));
                } else {
                    hello(m.getHello());
                }
                break;
            case RESULT:
                if (!attached) {
                    refuse(Status.INVALID_ARGUMENT.withDescription("the first message must be a Hello"));
                    break;
                }
                RemoteCall c = pending.remove(m.getResult().getCall());
                if (c != null) {
                    c.finish(m.getResult()); // else: a call that was cancelled or never made
                }
                break;
            case DETACH:
                LOG.info("component {} detaches: {}", key(), m.getDetach().getReason());
                break;
            default:
                refuse(Status.INVALID_ARGUMENT.withDescription("a message of an unknown kind"));
        }
    }

    @Override
    public void onError(Throwable t) {
        Status s = Status.fromThrowable(t);
        end("its stream broke (" + s.getCode() + (s.getDescription() == null ? "" : ": " + s.getDescription()) + ")");
    }

    @Override
    public void onCompleted() {
        end("it detached");
        synchronized (this) {
            try {
                out.onCompleted();
            } catch (RuntimeException e) {
                // the stream is gone already
            }
        }
    }

    private void hello(Hello h) {
        if (h.getProtocol() != PROTOCOL) {
            refuse(Status.FAILED_PRECONDITION.withDescription("this Goal Manager speaks protocol " + PROTOCOL
                    + " of goalmanager.remote.v1, the component " + h.getProtocol()));
            return;
        }
        if (h.getComponent().isBlank()) {
            refuse(Status.INVALID_ARGUMENT.withDescription("Hello.component (the component's name) is empty"));
            return;
        }
        if (!h.getAgent().isEmpty() && !AGENT.matcher(h.getAgent()).matches()) {
            refuse(Status.INVALID_ARGUMENT.withDescription("Hello.agent must be an agent name (identifier), got \""
                    + h.getAgent() + "\""));
            return;
        }
        name = h.getComponent();
        agent = h.getAgent().isEmpty() ? null : h.getAgent();
        List<String> warnings = new ArrayList<>();
        List<PrimitiveEntry> made = new ArrayList<>();
        try {
            for (int i = 0; i < h.getActionsCount(); i++) {
                ActionSpec spec = h.getActions(i);
                int index = i;
                boolean suspendable = spec.getSuspendable();
                PrimitiveEntry[] self = new PrimitiveEntry[1];
                self[0] = ActionSpecs.entry(spec, i, "remote:" + name, agent,
                        (goalId, actor, args) -> start(index, self[0], suspendable, goalId, actor, args), warnings);
                made.add(self[0]);
            }
        } catch (IllegalArgumentException e) {
            refuse(Status.INVALID_ARGUMENT.withDescription("component " + name + ": " + e.getMessage()));
            return;
        }
        String refusal = server.register(this);
        if (refusal != null) {
            refuse(Status.RESOURCE_EXHAUSTED.withDescription(refusal));
            return;
        }
        synchronized (entries) {
            entries.addAll(made);
        }
        db.addAll(made);
        attached = true;
        for (String w : warnings) {
            LOG.warn("component {}: {}", key(), w);
        }
        LOG.info("component {} attached from {} with {} actions", key(), peer, made.size());
        send(ManagerMessage.newBuilder().setWelcome(Welcome.newBuilder().setAgentName(server.agentName())
                .addAllWarnings(warnings)).build());
        if (closed) {
            removeEntries(); // closed while the entries went in: take them out again
        }
    }

    // ------------------------------------------------------------------ calls

    /** Starts a call of action {@code index}; fails at once when the component has gone. */
    private RemoteCall start(int index, PrimitiveEntry e, boolean suspendable, long goalId, Symbol actor, Object[] args) {
        long id = callIds.incrementAndGet();
        RemoteCall c = new RemoteCall(this, id, e.getName(), e.isObserver(), suspendable);
        Invoke.Builder inv = Invoke.newBuilder().setCall(id).setAction(index).setName(e.getName()).setGoal(goalId);
        try {
            inv.setActor(WireValues.encode(actor));
            for (int i = 0; i < args.length; i++) {
                // the declared type, as the method of a component in this process would receive it
                Object a = i < e.getInputs().size() ? Values.convert(args[i], e.getInputs().get(i).type().type()) : args[i];
                inv.addArgs(WireValues.encode(a));
            }
        } catch (ClassCastException | IllegalArgumentException x) {
            c.completeExceptionally(new ActionFailure(ActionStatus.FAIL, new Predicate("badArgument",
                    new Symbol(e.getName()), new Symbol(x.getMessage()))));
            return c;
        }
        pending.put(id, c);
        if (closed) {
            pending.remove(id);
            c.completeExceptionally(lostFailure());
            return c;
        }
        send(ManagerMessage.newBuilder().setInvoke(inv).build());
        return c;
    }

    void cancelled(RemoteCall c) {
        if (pending.remove(c.id()) != null) {
            send(ManagerMessage.newBuilder().setCancel(CancelCall.newBuilder().setCall(c.id())).build());
        }
    }

    void pause(RemoteCall c, boolean suspend) {
        if (pending.containsKey(c.id())) {
            send(suspend ? ManagerMessage.newBuilder().setSuspend(SuspendCall.newBuilder().setCall(c.id())).build()
                    : ManagerMessage.newBuilder().setResume(ResumeCall.newBuilder().setCall(c.id())).build());
        }
    }

    /** gRPC streams take one message at a time: goal threads and the transport send in turn. */
    private void send(ManagerMessage m) {
        if (closed && !m.hasWelcome()) {
            return;
        }
        try {
            synchronized (this) {
                out.onNext(m);
            }
        } catch (RuntimeException e) {
            end("sending to it failed (" + e.getMessage() + ")");
        }
    }

    // ------------------------------------------------------------------ the end

    /** Ends the stream from this side (replaced, refused, or the server closes). */
    void close(Status why) {
        boolean first = !closed;
        end(why.getDescription());
        if (first) {
            synchronized (this) {
                try {
                    out.onError(why.asRuntimeException());
                } catch (RuntimeException e) {
                    // the stream is gone already
                }
            }
        }
    }

    private void refuse(Status why) {
        LOG.warn("refused component {} from {}: {}", name == null ? "(no name yet)" : key(), peer, why.getDescription());
        close(why);
    }

    private void end(String reason) {
        synchronized (this) {
            if (closed) {
                return;
            }
            closed = true;
        }
        if (name == null) {
            return; // never attached
        }
        server.unregister(this);
        removeEntries();
        ActionFailure f = lostFailure();
        int failed = 0;
        for (RemoteCall c : pending.values()) {
            if (c.completeExceptionally(f)) {
                failed++;
            }
        }
        pending.clear();
        if (attached) {
            LOG.info("component {} is gone: {}; its {} actions left the database, {} calls in flight failed",
                    key(), reason, actionCount(), failed);
        }
    }

    private void removeEntries() {
        List<PrimitiveEntry> gone;
        synchronized (entries) {
            gone = new ArrayList<>(entries);
        }
        for (PrimitiveEntry e : gone) {
            db.remove(e);
        }
    }

    /** {@code componentLost(NAME)}: the fail condition of a call whose component went away. */
    private ActionFailure lostFailure() {
        ActionFailure f = lost;
        if (f == null) {
            f = new ActionFailure(ActionStatus.FAIL, new Predicate("componentLost", new Symbol(name)));
            lost = f;
        }
        return f;
    }
}
