package io.goalmanager.remote;

import io.goalmanager.remote.proto.CallResult;
import io.goalmanager.remote.proto.ComponentMessage;
import io.goalmanager.remote.proto.Detach;
import io.goalmanager.remote.proto.Invoke;
import io.goalmanager.remote.proto.ManagerMessage;
import io.grpc.Status;
import io.grpc.stub.ClientCallStreamObserver;
import io.grpc.stub.ClientResponseObserver;

import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ExecutorService;

/**
 * One attachment of a {@link RemoteComponent}: the stream that carries its Hello, then the Goal
 * Manager's calls, each on a thread of its own, until it ends. Cancels interrupt the call's thread;
 * when the stream ends, every call in flight is stopped.
 */
final class ComponentStream implements ClientResponseObserver<ComponentMessage, ManagerMessage> {
    /** What the component learns from its stream. Called on gRPC's threads: be quick. */
    interface Host {
        /** The Goal Manager took the component's actions. */
        void welcomed(List<String> warnings);

        /** The stream ended; {@code wasWelcomed} when it had been welcomed. */
        void ended(boolean wasWelcomed);
    }

    private final ExecutorService calls;
    private final LocalInvoker invoker;
    private final Host host;
    private final CountDownLatch ended = new CountDownLatch(1);
    private final Map<Long, RunningCall> running = new ConcurrentHashMap<>();
    private volatile ClientCallStreamObserver<ComponentMessage> requests;
    private volatile boolean welcomed;
    private volatile boolean over;
    private volatile Status status;

    ComponentStream(ExecutorService calls, LocalInvoker invoker, Host host) {
        this.calls = calls;
        this.invoker = invoker;
        this.host = host;
    }

    /** Waits until the stream ended. */
    void awaitEnd() throws InterruptedException {
        ended.await();
    }

    /** True when the Goal Manager welcomed the component on this stream. */
    boolean welcomed() {
        return welcomed;
    }

    /** How the stream ended (null while it runs). */
    Status status() {
        return status;
    }

    @Override
    public void beforeStart(ClientCallStreamObserver<ComponentMessage> requestStream) {
        this.requests = requestStream;
    }

    @Override
    public void onNext(ManagerMessage m) {
        switch (m.getKindCase()) {
            case WELCOME:
                welcomed = true;
                host.welcomed(m.getWelcome().getWarningsList());
                break;
            case INVOKE: {
                Invoke inv = m.getInvoke();
                RunningCall c = new RunningCall(inv.getCall(), inv.getGoal());
                running.put(inv.getCall(), c);
                try {
                    calls.execute(() -> run(c, inv));
                } catch (RuntimeException e) { // closing
                    running.remove(inv.getCall());
                    send(result(CallOutcomes.canceled(inv.getCall())));
                }
                break;
            }
            case CANCEL: {
                RunningCall c = running.get(m.getCancel().getCall());
                if (c != null) {
                    c.cancel();
                }
                break;
            }
            case SUSPEND:
            case RESUME: {
                long id = m.hasSuspend() ? m.getSuspend().getCall() : m.getResume().getCall();
                RunningCall c = running.get(id);
                if (c != null) {
                    c.pause(m.hasSuspend());
                }
                break;
            }
            default:
                break; // a message of a newer contract: ignored
        }
    }

    @Override
    public void onError(Throwable t) {
        status = Status.fromThrowable(t);
        finish();
    }

    @Override
    public void onCompleted() {
        status = Status.UNAVAILABLE.withDescription("the Goal Manager ended the stream");
        finish();
    }

    /** The Goal Manager has failed every call in flight: they are stopped here too. */
    private void finish() {
        over = true;
        host.ended(welcomed);
        for (RunningCall c : running.values()) {
            c.cancel();
        }
        ended.countDown();
    }

    void detach(String reason) {
        for (RunningCall c : running.values()) {
            c.cancel();
        }
        send(ComponentMessage.newBuilder().setDetach(Detach.newBuilder().setReason(reason)).build());
        synchronized (this) {
            try {
                requests.onCompleted();
            } catch (RuntimeException e) {
                // already gone
            }
        }
    }

    String reason() {
        if (status == null) {
            return "unknown";
        }
        return status.getCode() + (status.getDescription() == null ? "" : ": " + status.getDescription())
                + (status.getCause() == null || status.getDescription() != null ? "" : ": " + status.getCause().getMessage());
    }

    /** One message at a time on a gRPC stream: call threads answer in turn. */
    void send(ComponentMessage m) {
        if (over) {
            return;
        }
        synchronized (this) {
            try {
                requests.onNext(m);
            } catch (RuntimeException e) {
                // the stream ended meanwhile: the Goal Manager no longer waits for this
            }
        }
    }

    private void run(RunningCall c, Invoke inv) {
        CallResult r;
        c.begin();
        CallControl.enter(c);
        try {
            r = invoker.invoke(c, inv);
        } finally {
            CallControl.exit();
            c.end();
            running.remove(inv.getCall());
        }
        send(result(r));
    }

    private static ComponentMessage result(CallResult r) {
        return ComponentMessage.newBuilder().setResult(r).build();
    }
}
