package io.goalmanager.remote;

import io.goalmanager.db.ActionDatabase;
import io.goalmanager.remote.proto.ComponentMessage;
import io.goalmanager.remote.proto.ComponentsGrpc;
import io.goalmanager.remote.proto.ManagerMessage;
import io.grpc.Context;
import io.grpc.Contexts;
import io.grpc.Grpc;
import io.grpc.InsecureServerCredentials;
import io.grpc.Metadata;
import io.grpc.Server;
import io.grpc.ServerCall;
import io.grpc.ServerCallHandler;
import io.grpc.ServerCredentials;
import io.grpc.ServerInterceptor;
import io.grpc.ServerInterceptors;
import io.grpc.Status;
import io.grpc.TlsServerCredentials;
import io.grpc.netty.shaded.io.grpc.netty.NettyServerBuilder;
import io.grpc.netty.shaded.io.netty.channel.EventLoopGroup;
import io.grpc.stub.StreamObserver;
import org.apache.logging.log4j.LogManager;
import org.apache.logging.log4j.Logger;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.net.InetSocketAddress;
import java.net.SocketAddress;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.TimeUnit;

/**
 * Where components in other processes attach to a Goal Manager ({@code -grpcport}): a gRPC server
 * for the contract {@code goalmanager.remote.v1.Components} of {@code src/main/proto}. Each
 * attached component's actions are primitives in the Action Database while its stream is open.
 * See {@code docs/remote.md}.
 */
public final class RemoteServer implements AutoCloseable {
    private static final Logger LOG = LogManager.getLogger(RemoteServer.class);
    private static final Context.Key<String> PEER = Context.key("goalmanager-peer");

    /** An attached component, as {@link #getComponents()} lists it. */
    public record AttachedComponent(String name, String agent, String peer, int actions, int callsInFlight) {
    }

    private final ActionDatabase db;
    private final String agentName;
    private final RemoteConfig config;
    private final EventLoopGroup boss;
    private final EventLoopGroup workers;
    private final Server server;
    private final Map<String, ComponentSession> sessions = new ConcurrentHashMap<>();
    private volatile boolean closed;

    private RemoteServer(ActionDatabase db, String agentName, RemoteConfig config, String threadPrefix) throws IOException {
        this.db = db;
        this.agentName = agentName;
        this.config = config;
        ServerCredentials credentials = config.tls()
                ? TlsServerCredentials.create(config.certChain().toFile(), config.privateKey().toFile())
                : InsecureServerCredentials.create();
        this.boss = Transport.group(1, threadPrefix + "-grpc-accept");
        this.workers = Transport.group(2, threadPrefix + "-grpc");
        List<ServerInterceptor> interceptors = new ArrayList<>();
        interceptors.add(peerInterceptor());
        if (config.token() != null) {
            interceptors.add(BearerToken.check(config.token()));
        }
        try {
            this.server = NettyServerBuilder.forAddress(new InetSocketAddress(config.host(), config.port()), credentials)
                    .channelType(Transport.serverChannel()).bossEventLoopGroup(boss).workerEventLoopGroup(workers)
                    // messages are handled on the transport's threads: they only complete calls and
                    // change the database, nothing that blocks
                    .directExecutor()
                    .keepAliveTime(config.keepAliveMillis(), TimeUnit.MILLISECONDS)
                    .keepAliveTimeout(config.keepAliveTimeoutMillis(), TimeUnit.MILLISECONDS)
                    .permitKeepAliveTime(1, TimeUnit.SECONDS).permitKeepAliveWithoutCalls(true)
                    .addService(ServerInterceptors.intercept(new Service(), interceptors))
                    .build().start();
        } catch (IOException | RuntimeException e) {
            shutdownGroups();
            throw e;
        }
    }

    /**
     * Starts serving; components' actions go into {@code db}.
     *
     * @param agentName    the Goal Manager's agent name (told to components)
     * @param threadPrefix prefix of the server's thread names ({@code gm-self})
     * @throws UncheckedIOException when the address cannot be bound or the TLS files cannot be read
     */
    public static RemoteServer start(ActionDatabase db, String agentName, RemoteConfig config, String threadPrefix) {
        try {
            return new RemoteServer(db, agentName, config, threadPrefix);
        } catch (IOException e) {
            String what = e.getMessage();
            Throwable c = e.getCause();
            if (c != null && c.getMessage() != null && (what == null || !what.contains(c.getMessage()))) {
                what = (what == null ? "" : what + ": ") + c.getMessage();
            }
            throw new UncheckedIOException("cannot serve remote components on " + config.host() + ":" + config.port()
                    + ": " + what, e);
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException("cannot serve remote components with TLS: " + e.getMessage(), e);
        }
    }

    /** The port components attach to. */
    public int getPort() {
        return getAddress().getPort();
    }

    public InetSocketAddress getAddress() {
        for (SocketAddress a : server.getListenSockets()) {
            if (a instanceof InetSocketAddress) {
                return (InetSocketAddress) a;
            }
        }
        throw new IllegalStateException("the server listens on no address");
    }

    public RemoteConfig getConfig() {
        return config;
    }

    /** The components attached now, by name. */
    public List<AttachedComponent> getComponents() {
        List<AttachedComponent> out = new ArrayList<>();
        for (ComponentSession s : sessions.values()) {
            out.add(new AttachedComponent(s.name(), s.agent(), s.peer(), s.actionCount(), s.callsInFlight()));
        }
        out.sort(Comparator.comparing(AttachedComponent::name));
        return out;
    }

    /**
     * Ends a component's stream from this side, as if it had gone (its actions leave, its calls in
     * flight fail); it may attach again. False when no such component is attached.
     *
     * @param agent the agent it is attached for, or null
     */
    public boolean detach(String name, String agent) {
        ComponentSession s = sessions.get(agent == null ? name : name + "@agent:" + agent);
        if (s == null) {
            return false;
        }
        s.close(Status.UNAVAILABLE.withDescription("detached by the Goal Manager"));
        return true;
    }

    String agentName() {
        return agentName;
    }

    /** Records an attached session, replacing an older stream of the same component; a refusal text or null. */
    String register(ComponentSession s) {
        ComponentSession old;
        synchronized (sessions) {
            if (closed) {
                return "the Goal Manager is closing";
            }
            old = sessions.get(s.key());
            if (old == null && sessions.size() >= config.maxComponents()) {
                return "already " + sessions.size() + " components attached (the limit)";
            }
            sessions.put(s.key(), s);
        }
        if (old != null) {
            LOG.info("component {} attached again from {}: its older stream from {} is closed", s.key(), s.peer(), old.peer());
            old.close(Status.ALREADY_EXISTS.withDescription("the component attached again on another stream"));
        }
        return null;
    }

    void unregister(ComponentSession s) {
        sessions.remove(s.key(), s);
    }

    /** Detaches every component (their calls in flight fail) and stops the server and its threads. */
    @Override
    public void close() {
        List<ComponentSession> all;
        synchronized (sessions) {
            if (closed) {
                return;
            }
            closed = true;
            all = new ArrayList<>(sessions.values());
        }
        for (ComponentSession s : all) {
            s.close(Status.UNAVAILABLE.withDescription("the Goal Manager is closing"));
        }
        server.shutdown();
        try {
            if (!server.awaitTermination(2, TimeUnit.SECONDS)) {
                server.shutdownNow();
                server.awaitTermination(2, TimeUnit.SECONDS);
            }
        } catch (InterruptedException e) {
            server.shutdownNow();
            Thread.currentThread().interrupt();
        }
        shutdownGroups();
    }

    private void shutdownGroups() {
        boss.shutdownGracefully(0, 1, TimeUnit.SECONDS);
        workers.shutdownGracefully(0, 1, TimeUnit.SECONDS);
        boss.terminationFuture().awaitUninterruptibly(5, TimeUnit.SECONDS);
        workers.terminationFuture().awaitUninterruptibly(5, TimeUnit.SECONDS);
    }

    /** Puts the component's address into the call's context, for log lines. */
    private static ServerInterceptor peerInterceptor() {
        return new ServerInterceptor() {
            @Override
            public <Q, A> ServerCall.Listener<Q> interceptCall(ServerCall<Q, A> call, Metadata headers,
                                                              ServerCallHandler<Q, A> next) {
                SocketAddress a = call.getAttributes().get(Grpc.TRANSPORT_ATTR_REMOTE_ADDR);
                return Contexts.interceptCall(Context.current().withValue(PEER, String.valueOf(a)), call, headers, next);
            }
        };
    }

    private final class Service extends ComponentsGrpc.ComponentsImplBase {
        @Override
        public StreamObserver<ComponentMessage> attach(StreamObserver<ManagerMessage> out) {
            return new ComponentSession(RemoteServer.this, db, out, PEER.get());
        }
    }
}
