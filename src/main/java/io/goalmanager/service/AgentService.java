package io.goalmanager.service;

import com.fasterxml.jackson.core.StreamReadFeature;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.json.JsonMapper;
import io.goalmanager.GoalManagerImpl;
import io.goalmanager.goal.GoalListener;
import org.apache.logging.log4j.LogManager;
import org.apache.logging.log4j.Logger;
import org.eclipse.jetty.io.ManagedSelector;
import org.eclipse.jetty.server.HttpConfiguration;
import org.eclipse.jetty.server.HttpConnectionFactory;
import org.eclipse.jetty.server.NetworkConnectionLimit;
import org.eclipse.jetty.server.Server;
import org.eclipse.jetty.util.thread.ScheduledExecutorScheduler;

import java.io.IOException;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.StandardSocketOptions;
import java.nio.channels.ServerSocketChannel;
import java.util.Collection;
import java.util.concurrent.atomic.AtomicBoolean;

/**
 * The HTTP/JSON API of a Goal Manager (docs/service.md): goals, actions, scripts, beliefs and a
 * server-sent event stream, on Jetty. Reads and writes never block a thread: a slow or stalled
 * client costs its connection, a parked long poll or an idle event stream no thread at all.
 *
 * <pre>{@code
 * try (AgentService api = AgentService.start(gm, ServiceConfig.builder().port(8080).build())) {
 *     ... // curl http://127.0.0.1:8080/goals
 * }
 * }</pre>
 *
 * <p>Each service owns its threads (named {@code gm-AGENT-http-PORT-...}), listeners and limits; two services
 * in one JVM share nothing. {@link #close()} answers parked requests, ends event streams, stops the
 * server and every thread it started; it leaves the Goal Manager running (its owner closes it).
 */
public final class AgentService implements AutoCloseable {
    private static final Logger LOG = LogManager.getLogger(AgentService.class);
    /** Name of the logger of the access log (one line per request, stderr by default). */
    public static final String ACCESS_LOGGER = "io.goalmanager.service.access";
    /** Connections closed while the connection limit is reached are idle this long at most. */
    private static final long IDLE_WHEN_LIMITED_MILLIS = 5_000;

    private final GoalManagerImpl gm;
    private final ServiceConfig config;
    private final Server server;
    private final ServiceConnector connector;
    private final ServerThreads pool;
    private final InetSocketAddress address;
    private final InFlight inFlight = new InFlight();
    private final GoalWaiters waiters;
    private final EventHub events;
    private final HeaderDeadlines headerDeadlines;
    private final ApiHandler handler;
    private final GoalListener goalListener;
    private final AtomicBoolean closed = new AtomicBoolean();

    private AgentService(GoalManagerImpl gm, ServiceConfig config, ServerSocketChannel channel) throws IOException {
        this.gm = gm;
        this.config = config;
        InetSocketAddress local = (InetSocketAddress) channel.getLocalAddress();
        this.address = local;
        String name = threadPrefix(gm, local.getPort());

        // the handlers' threads; acceptor and selector run on two more, and one more waits, when there
        // are several, to take over the selector's work (Jetty's reserved thread: less latency)
        int reserved = config.workerThreads() >= 4 ? 1 : 0;
        int threads = config.workerThreads() + 2 + reserved;
        ServerThreads pool = new ServerThreads(threads, Math.min(4, threads));
        pool.setReservedThreads(reserved);
        pool.setName(name + "-worker");
        pool.setDaemon(true);
        pool.setStopTimeout(1_000);
        this.pool = pool;
        ScheduledExecutorScheduler scheduler = new ScheduledExecutorScheduler(name + "-timer", true);
        this.server = new Server(pool, scheduler, null);

        HttpConfiguration http = new HttpConfiguration();
        http.setSendServerVersion(false);
        http.setSendXPoweredBy(false);
        this.connector = new ServiceConnector(server, new HttpConnectionFactory(http));
        connector.setHost(OriginPolicy.literal(local.getAddress()));
        connector.setIdleTimeout(config.idleTimeoutMillis());
        connector.setAcceptQueueSize(config.backlog());
        NetworkConnectionLimit limit = new NetworkConnectionLimit(config.maxConnections(), connector);
        limit.setEndPointIdleTimeout(Math.min(config.idleTimeoutMillis(), IDLE_WHEN_LIMITED_MILLIS));
        server.addBean(limit);
        server.addConnector(connector);

        ObjectMapper json = JsonMapper.builder()
                .enable(StreamReadFeature.STRICT_DUPLICATE_DETECTION)
                .enable(DeserializationFeature.FAIL_ON_TRAILING_TOKENS)
                .build();
        ServiceContext ctx = new ServiceContext(gm, config, json, pool, scheduler, LogManager.getLogger(ACCESS_LOGGER), inFlight);
        JsonViews views = new JsonViews(json);
        this.waiters = new GoalWaiters(ctx);
        this.events = new EventHub(ctx, views);
        this.headerDeadlines = new HeaderDeadlines(ctx);
        connector.addEventListener(headerDeadlines);
        this.handler = new ApiHandler(ctx, new OriginPolicy(config, local), new GoalEndpoints(ctx, views, waiters),
                new BeliefEndpoints(ctx, views), new DatabaseEndpoints(ctx, views), events);
        server.setHandler(handler);
        server.setErrorHandler(new JsonErrorHandler(json));
        this.goalListener = info -> {
            waiters.goalChanged(info);
            events.goalChanged(info);
        };
        connector.open(channel);
    }

    /**
     * Binds {@code config.host():config.port()} and starts serving {@code gm}.
     *
     * @throws IOException when the address cannot be bound (in use: {@link java.net.BindException}, or
     *                     not an address of this host)
     */
    public static AgentService start(GoalManagerImpl gm, ServiceConfig config) throws IOException {
        InetSocketAddress addr = new InetSocketAddress(InetAddress.getByName(config.host()), config.port());
        // bound here, not by Jetty: the port (chosen when 0) names the threads, and a port in use is a plain BindException
        ServerSocketChannel channel = ServerSocketChannel.open();
        AgentService s;
        try {
            channel.setOption(StandardSocketOptions.SO_REUSEADDR, true);
            channel.bind(addr, config.backlog());
            s = new AgentService(gm, config, channel);
        } catch (IOException | RuntimeException e) {
            channel.close();
            throw e;
        }
        s.begin();
        return s;
    }

    /** {@code gm-AGENT-http-PORT}: the prefix of every thread of this service. */
    static String threadPrefix(GoalManagerImpl gm, int port) {
        return "gm-" + gm.getAgentName() + "-http-" + port;
    }

    private void begin() throws IOException {
        gm.addGoalListener(goalListener);
        gm.getEnvironment().addListener(events);
        gm.getStateMachine().addListener(events);
        try {
            server.start();
            // the connector has one selector (see the constructor); should Jetty make more, Jetty's way stays
            Collection<ManagedSelector> selectors = connector.getSelectorManager().getBeans(ManagedSelector.class);
            if (selectors.size() == 1) {
                pool.resumeOn(selectors.iterator().next());
            }
        } catch (Exception e) {
            close();
            throw e instanceof IOException io ? io : new IOException("the HTTP server did not start: " + e, e);
        }
        events.start();
        headerDeadlines.start();
        LOG.debug("serving {} on {}", gm.getAgentName(), getUrl());
    }

    /** The port the service listens on (the chosen one when started with port 0). */
    public int getPort() {
        return address.getPort();
    }

    /** The bound address. */
    public InetSocketAddress getAddress() {
        return address;
    }

    /** {@code http://HOST:PORT}, for clients. */
    public String getUrl() {
        return "http://" + OriginPolicy.literal(address.getAddress()) + ":" + getPort();
    }

    public ServiceConfig getConfig() {
        return config;
    }

    /** Requests not yet answered (parked long polls and open event streams included). */
    public int getRequestsInFlight() {
        return inFlight.count();
    }

    /** Long polls parked until their goal ends (for tests). */
    int getParkedRequests() {
        return waiters.size();
    }

    /** Connections resumed on the selector after an answer written by another thread (for tests). */
    long getResumedOnSelector() {
        return pool.resumedOnSelector();
    }

    /** Reads of connections left to the selector (for tests). */
    long getReadsSkipped() {
        return connector.readsSkipped();
    }

    /** Goal-thread wake-ups done at the end of a selector pass (for tests). */
    long getWakeUpsAtPassEnd() {
        return pool.wakeUpsAtPassEnd();
    }

    /** Open connections (for tests). */
    int getConnections() {
        return headerDeadlines.connections();
    }

    /** Open {@code /events} streams. */
    public int getEventSubscribers() {
        return events.subscriberCount();
    }

    /**
     * First step of stopping: new requests get 503, while long polls and event streams go on, so that
     * clients still see the goals being cancelled. {@link #close()} does the rest.
     */
    public void stopAccepting() {
        handler.drain();
    }

    /**
     * Stops the service: new requests get 503, parked long polls are answered with the goal as it is,
     * event streams end with a {@code shutdown} event, then the server and every thread it started stop
     * (within {@link ServiceConfig#stopGraceMillis()} plus about a second).
     */
    @Override
    public void close() {
        if (!closed.compareAndSet(false, true)) {
            return;
        }
        handler.drain();
        gm.removeGoalListener(goalListener);
        gm.getEnvironment().removeListener(events);
        gm.getStateMachine().removeListener(events);
        waiters.releaseAll();
        events.close();
        try {
            if (!inFlight.awaitIdle(config.stopGraceMillis())) {
                events.abort();
                LOG.warn("{}: {} requests still in flight after {} ms: closing their connections",
                        getUrl(), inFlight.count(), config.stopGraceMillis());
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        headerDeadlines.stop();
        try {
            server.stop();
        } catch (Exception e) {
            LOG.warn("{}: stopping the HTTP server: {}", getUrl(), e.toString());
        }
        LOG.debug("stopped {}", getUrl());
    }
}
