package io.goalmanager.remote;

import io.goalmanager.db.ComponentScanner;
import io.goalmanager.db.PrimitiveEntry;
import io.goalmanager.remote.proto.ComponentMessage;
import io.goalmanager.remote.proto.ComponentsGrpc;
import io.goalmanager.remote.proto.Hello;
import io.grpc.ChannelCredentials;
import io.grpc.InsecureChannelCredentials;
import io.grpc.ManagedChannel;
import io.grpc.Status;
import io.grpc.TlsChannelCredentials;
import io.grpc.netty.shaded.io.grpc.netty.NettyChannelBuilder;
import io.grpc.netty.shaded.io.netty.channel.EventLoopGroup;
import org.apache.logging.log4j.LogManager;
import org.apache.logging.log4j.Logger;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.SynchronousQueue;
import java.util.concurrent.ThreadLocalRandom;
import java.util.concurrent.ThreadPoolExecutor;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;

/**
 * Runs an annotated component ({@code @Action}, {@code @Condition}, {@code @Effect},
 * {@code @Observes}) in this process for a Goal Manager in another one, unchanged:
 *
 * <pre>{@code
 * RemoteComponent arm = RemoteComponent.attach("robot-pc:50051", new ArmDriver(), "agent:robot1");
 * ...
 * arm.close();   // its actions leave the Goal Manager's database
 * }</pre>
 *
 * It keeps one stream of the contract {@code goalmanager.remote.v1.Components} open, attaches
 * again with back-off when the stream breaks (the Goal Manager restarted, the network came back),
 * runs every call on a thread of its own and interrupts that thread when the Goal Manager cancels
 * the call (goal cancelled, action timed out, overall condition violated, or the stream lost).
 * {@link #main} attaches a component class from the command line. See {@code docs/remote.md}.
 */
public final class RemoteComponent implements AutoCloseable {
    private static final Logger LOG = LogManager.getLogger(RemoteComponent.class);
    /** Refusals that attaching again cannot cure: the component stops trying. */
    private static final Set<Status.Code> FATAL = Set.of(Status.Code.UNAUTHENTICATED, Status.Code.PERMISSION_DENIED,
            Status.Code.INVALID_ARGUMENT, Status.Code.FAILED_PRECONDITION, Status.Code.UNIMPLEMENTED,
            Status.Code.ALREADY_EXISTS);

    /** Told when the component attaches and when its stream ends. Called on internal threads: be quick. */
    public interface Listener {
        /** Attached (again): its actions are in the Goal Manager's database. */
        default void attached(String target, int actions, List<String> warnings) {
        }

        /** The stream ended; {@code retrying} is false when the component gave up (see {@link #getRefusal()}). */
        default void lost(String reason, boolean retrying) {
        }
    }

    private final String target;
    private final Object component;
    private final String name;
    private final String agent;
    private final List<PrimitiveEntry> actions;
    private final LocalInvoker invoker;
    private final Hello hello;
    private final Listener listener;
    private final Duration initialBackoff;
    private final Duration maxBackoff;
    private final EventLoopGroup group;
    private final ManagedChannel channel;
    private final ComponentsGrpc.ComponentsStub stub;
    private final ExecutorService calls;
    private final Thread connector;
    private final CountDownLatch stopped = new CountDownLatch(1);
    private final Object state = new Object();
    private final AtomicInteger attachments = new AtomicInteger();
    private volatile ComponentStream current;
    private volatile boolean attached;
    private volatile boolean closed;
    private volatile String refusal;

    private RemoteComponent(Builder b) {
        this.target = b.target;
        this.component = b.component;
        String agentName = null;
        for (String g : b.groups) {
            if (!g.startsWith("agent:") || g.length() == "agent:".length()) {
                throw new IllegalArgumentException("unknown group " + g + ": the only group is agent:NAME");
            }
            agentName = g.substring("agent:".length());
        }
        this.agent = agentName;
        this.name = b.name != null ? b.name : component.getClass().getName();
        this.listener = b.listener;
        this.initialBackoff = b.initialBackoff;
        this.maxBackoff = b.maxBackoff;
        ComponentScanner.Scan scan = ComponentScanner.scan(component, agent);
        for (String w : scan.warnings()) {
            LOG.warn(w);
        }
        List<PrimitiveEntry> usable = new ArrayList<>();
        Hello.Builder h = Hello.newBuilder().setProtocol(ComponentSession.PROTOCOL).setComponent(name)
                .setAgent(agent == null ? "" : agent);
        Set<String> suspendable = new HashSet<>(b.suspendable);
        for (PrimitiveEntry e : scan.entries()) {
            if (e.passesContext()) {
                LOG.warn("{}.{} takes a CallContext (the Goal Manager's own state): it cannot run in another process"
                        + " and is not offered", component.getClass().getName(), e.getName());
                continue;
            }
            usable.add(e);
            h.addActions(ActionSpecs.describe(e, suspendable.remove(e.getName())));
        }
        if (!suspendable.isEmpty()) {
            throw new IllegalArgumentException("suspendable actions that " + component.getClass().getName()
                    + " does not have: " + suspendable);
        }
        this.actions = usable;
        this.invoker = new LocalInvoker(component, usable);
        this.hello = h.build();
        String threads = "remote-" + component.getClass().getSimpleName();
        ChannelCredentials credentials;
        try {
            credentials = b.tls ? (b.trust == null ? TlsChannelCredentials.create()
                    : TlsChannelCredentials.newBuilder().trustManager(b.trust.toFile()).build())
                    : InsecureChannelCredentials.create();
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read the trusted certificates " + b.trust + ": " + e.getMessage(), e);
        }
        this.group = Transport.group(1, threads + "-grpc");
        this.calls = new ThreadPoolExecutor(0, Integer.MAX_VALUE, 30, TimeUnit.SECONDS, new SynchronousQueue<>(),
                new NamedThreads(threads + "-call"));
        this.channel = NettyChannelBuilder.forTarget(target, credentials).channelType(Transport.channel())
                .eventLoopGroup(group).directExecutor()
                .offloadExecutor(calls) // name resolution: on our threads, not gRPC's shared ones
                // a Goal Manager that went silent (network partition) is noticed within ~15 s
                .keepAliveTime(10, TimeUnit.SECONDS).keepAliveTimeout(5, TimeUnit.SECONDS).keepAliveWithoutCalls(true)
                .build();
        ComponentsGrpc.ComponentsStub s = ComponentsGrpc.newStub(channel);
        this.stub = b.token == null ? s : s.withCallCredentials(BearerToken.send(b.token));
        this.connector = new Thread(this::connectLoop, threads + "-connect");
        this.connector.setDaemon(true);
    }

    /**
     * Attaches {@code component} to the Goal Manager at {@code target} ({@code host:port}) and
     * keeps it attached until {@link #close()}; returns at once (see {@link #awaitAttached}).
     *
     * @param groups {@code agent:NAME} makes the primitives that agent's
     */
    public static RemoteComponent attach(String target, Object component, String... groups) {
        return builder(target, component).groups(groups).attach();
    }

    /** A builder for the other settings: token, TLS, name, back-off, suspendable actions. */
    public static Builder builder(String target, Object component) {
        return new Builder(target, component);
    }

    private RemoteComponent start() {
        connector.start();
        return this;
    }

    /** Waits until the component is attached; false when the time ran out or it gave up. */
    public boolean awaitAttached(long timeout, TimeUnit unit) throws InterruptedException {
        long deadline = System.nanoTime() + unit.toNanos(timeout);
        synchronized (state) {
            long left;
            while (!attached && refusal == null && !closed && (left = deadline - System.nanoTime()) > 0) {
                TimeUnit.NANOSECONDS.timedWait(state, left);
            }
            return attached;
        }
    }

    /** True while the Goal Manager has its actions. */
    public boolean isAttached() {
        return attached;
    }

    /** How often it has attached so far (1 after the first attach, more after reconnects). */
    public int getAttachments() {
        return attachments.get();
    }

    /** Why the Goal Manager refused it for good (wrong token, bad announcement), or null. */
    public String getRefusal() {
        return refusal;
    }

    /** The component's name as the Goal Manager knows it ({@code remote:NAME} is its actions' source). */
    public String getName() {
        return name;
    }

    /** Waits until the component stopped trying (refused for good, or closed). */
    public boolean awaitStopped(long timeout, TimeUnit unit) throws InterruptedException {
        return stopped.await(timeout, unit);
    }

    /** Detaches: running calls are interrupted, the stream ends, threads stop. */
    @Override
    public void close() {
        synchronized (state) {
            if (closed) {
                return;
            }
            closed = true;
            state.notifyAll();
        }
        ComponentStream s = current;
        if (s != null) {
            s.detach("the component is closing");
        }
        connector.interrupt();
        try {
            connector.join(5_000);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        channel.shutdown();
        try {
            if (!channel.awaitTermination(2, TimeUnit.SECONDS)) {
                channel.shutdownNow();
            }
        } catch (InterruptedException e) {
            channel.shutdownNow();
            Thread.currentThread().interrupt();
        }
        calls.shutdownNow();
        group.shutdownGracefully(0, 1, TimeUnit.SECONDS).awaitUninterruptibly(5, TimeUnit.SECONDS);
        stopped.countDown();
    }

    // ------------------------------------------------------------------ attaching, again and again

    private void connectLoop() {
        Duration delay = initialBackoff;
        try {
            while (!closed) {
                ComponentStream s = new ComponentStream(calls, invoker, streamHost);
                current = s;
                channel.resetConnectBackoff(); // a Goal Manager that came back is tried now, not after gRPC's own back-off
                stub.attach(s);
                s.send(ComponentMessage.newBuilder().setHello(hello).build());
                s.awaitEnd();
                current = null;
                if (closed) {
                    break;
                }
                boolean fatal = s.status() != null && FATAL.contains(s.status().getCode());
                String reason = s.reason();
                if (fatal) {
                    refusal = reason;
                    LOG.error("component {}: the Goal Manager at {} refused it: {}; giving up", name, target, reason);
                    synchronized (state) {
                        state.notifyAll();
                    }
                    listener.lost(reason, false);
                    break;
                }
                if (s.welcomed()) {
                    delay = initialBackoff;
                    LOG.info("component {}: lost the Goal Manager at {}: {}; attaching again", name, target, reason);
                } else {
                    LOG.debug("component {}: cannot attach to {}: {}; again in {} ms", name, target, reason, delay.toMillis());
                }
                listener.lost(reason, true);
                // jitter, so that many components do not come back all at the same moment
                long wait = (long) (delay.toMillis() * (0.8 + 0.4 * ThreadLocalRandom.current().nextDouble()));
                Thread.sleep(Math.max(1, wait));
                delay = delay.multipliedBy(2).compareTo(maxBackoff) > 0 ? maxBackoff : delay.multipliedBy(2);
            }
        } catch (InterruptedException e) {
            // closed
        } finally {
            stopped.countDown();
        }
    }

    /** What a stream tells this component. */
    private final ComponentStream.Host streamHost = new ComponentStream.Host() {
        @Override
        public void welcomed(List<String> warnings) {
            attachedTo(warnings);
        }

        @Override
        public void ended(boolean wasWelcomed) {
            streamEnded(wasWelcomed);
        }
    };

    /** The stream was welcomed: the Goal Manager has the component's actions. */
    private void attachedTo(List<String> warnings) {
        attachments.incrementAndGet();
        synchronized (state) {
            attached = true;
            state.notifyAll();
        }
        LOG.info("component {} attached to {} ({} actions)", name, target, actions.size());
        for (String w : warnings) {
            LOG.warn("component {}: the Goal Manager says: {}", name, w);
        }
        listener.attached(target, actions.size(), warnings);
    }

    /** The stream ended (its calls are stopped): no longer attached. */
    private void streamEnded(boolean wasWelcomed) {
        synchronized (state) {
            if (wasWelcomed) {
                attached = false;
            }
            state.notifyAll();
        }
    }

    // ------------------------------------------------------------------ settings

    /** Settings of a {@link RemoteComponent}; {@link #attach()} starts it. */
    public static final class Builder {
        private final String target;
        private final Object component;
        private final List<String> groups = new ArrayList<>();
        private final List<String> suspendable = new ArrayList<>();
        private String name;
        private String token;
        private boolean tls;
        private Path trust;
        private Duration initialBackoff = Duration.ofMillis(100);
        private Duration maxBackoff = Duration.ofSeconds(5);
        private Listener listener = new Listener() {
        };

        private Builder(String target, Object component) {
            this.target = java.util.Objects.requireNonNull(target, "target");
            this.component = java.util.Objects.requireNonNull(component, "component");
        }

        /** {@code agent:NAME}: the primitives are that agent's (default: generic). */
        public Builder groups(String... groups) {
            this.groups.addAll(List.of(groups));
            return this;
        }

        /** The name the Goal Manager knows it by (default: the component's class name). */
        public Builder name(String name) {
            if (name == null || name.isBlank()) {
                throw new IllegalArgumentException("the component's name cannot be empty");
            }
            this.name = name;
            return this;
        }

        /** The Goal Manager's token ({@code -token}), sent as {@code authorization: Bearer TOKEN}. */
        public Builder token(String token) {
            this.token = token == null || token.isEmpty() ? null : token;
            return this;
        }

        /** TLS, trusting the system's certificate authorities. */
        public Builder tls() {
            this.tls = true;
            return this;
        }

        /** TLS, trusting the certificates of this PEM file (the Goal Manager's own, when self-signed). */
        public Builder tls(Path trustedCertificates) {
            this.tls = true;
            this.trust = trustedCertificates;
            return this;
        }

        /** Waits between attempts to attach: from {@code initial}, doubling up to {@code max}. */
        public Builder backoff(Duration initial, Duration max) {
            if (initial.isNegative() || initial.isZero() || max.compareTo(initial) < 0) {
                throw new IllegalArgumentException("back-off needs 0 < initial <= max");
            }
            this.initialBackoff = initial;
            this.maxBackoff = max;
            return this;
        }

        /**
         * Actions that pause while their goal is suspended: their methods call
         * {@link CallControl#pausePoint()} between steps.
         */
        public Builder suspendable(String... actions) {
            this.suspendable.addAll(List.of(actions));
            return this;
        }

        public Builder listener(Listener listener) {
            this.listener = java.util.Objects.requireNonNull(listener, "listener");
            return this;
        }

        /**
         * Starts attaching (in the background, with reconnects).
         *
         * @throws IllegalArgumentException for a bad group or an annotation that does not parse
         */
        public RemoteComponent attach() {
            return new RemoteComponent(this).start();
        }
    }

    // ------------------------------------------------------------------ command line

    /**
     * {@code java -cp goal-manager.jar:COMPONENT-CLASSES io.goalmanager.remote.RemoteComponent
     * [-agent NAME] [-token SECRET] [-tls [-trust CERT.pem]] [-name NAME] [-suspendable ACTION]...
     * HOST:PORT CLASS}: instantiates CLASS (no-argument constructor) and keeps it attached until
     * SIGTERM/SIGINT. Exit code 2 for bad usage or when the Goal Manager refuses it for good.
     */
    public static void main(String[] args) {
        int code = RemoteComponentCli.run(args, System.err);
        if (code != 0) {
            System.exit(code);
        }
    }
}
