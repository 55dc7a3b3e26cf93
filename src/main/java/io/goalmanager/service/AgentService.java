package io.goalmanager.service;

import com.fasterxml.jackson.core.StreamReadFeature;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.json.JsonMapper;
import com.sun.net.httpserver.HttpServer;
import io.goalmanager.GoalManagerImpl;
import io.goalmanager.goal.GoalListener;
import org.apache.logging.log4j.LogManager;
import org.apache.logging.log4j.Logger;

import java.io.IOException;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.util.HashSet;
import java.util.Set;
import java.util.concurrent.ScheduledThreadPoolExecutor;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicInteger;

/**
 * The HTTP/JSON API of a Goal Manager (SPEC.md section 7, docs/service.md): goals, actions, scripts,
 * beliefs and a server-sent event stream, on the JDK's HTTP server.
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

    private final GoalManagerImpl gm;
    private final ServiceConfig config;
    private final HttpServer server;
    private final ScheduledThreadPoolExecutor timer;
    private final WorkerPool pool;
    private final InFlight inFlight = new InFlight();
    private final GoalWaiters waiters;
    private final EventHub events;
    private final ApiHandler handler;
    private final GoalListener goalListener;
    private final AtomicBoolean closed = new AtomicBoolean();
    private final int port;

    private AgentService(GoalManagerImpl gm, ServiceConfig config, HttpServer server) {
        this.gm = gm;
        this.config = config;
        this.server = server;
        this.port = server.getAddress().getPort();
        String name = threadPrefix(gm, port);
        AtomicInteger timers = new AtomicInteger();
        this.timer = new ScheduledThreadPoolExecutor(1, r -> {
            Thread t = new Thread(r, name + "-timer-" + timers.incrementAndGet());
            t.setDaemon(true);
            return t;
        });
        this.timer.setRemoveOnCancelPolicy(true); // cancelled long-poll timeouts must not pile up
        this.pool = new WorkerPool(name + "-worker", config.workerThreads(), config.requestTimeoutMillis(), timer);
        ObjectMapper json = JsonMapper.builder()
                .enable(StreamReadFeature.STRICT_DUPLICATE_DETECTION)
                .enable(DeserializationFeature.FAIL_ON_TRAILING_TOKENS)
                .build();
        ServiceContext ctx = new ServiceContext(gm, config, json, pool, timer, LogManager.getLogger(ACCESS_LOGGER), inFlight);
        JsonViews views = new JsonViews(json);
        this.waiters = new GoalWaiters(ctx);
        this.events = new EventHub(ctx, views);
        this.handler = new ApiHandler(ctx, new GoalEndpoints(ctx, views, waiters), new BeliefEndpoints(ctx, views),
                new DatabaseEndpoints(ctx, views), events);
        this.goalListener = info -> {
            waiters.goalChanged(info);
            events.goalChanged(info);
        };
    }

    /**
     * Binds {@code config.host():config.port()} and starts serving {@code gm}.
     *
     * @throws IOException when the address cannot be bound (in use, or not an address of this host)
     */
    public static AgentService start(GoalManagerImpl gm, ServiceConfig config) throws IOException {
        // The JDK server writes headers and body of a response separately; without TCP_NODELAY, Nagle's
        // algorithm and delayed ACKs add ~40 ms to every answer. The JDK reads this once per process,
        // so it is set only when the user did not choose.
        if (System.getProperty("sun.net.httpserver.nodelay") == null) {
            System.setProperty("sun.net.httpserver.nodelay", "true");
        }
        InetSocketAddress addr = new InetSocketAddress(InetAddress.getByName(config.host()), config.port());
        Set<Thread> before = new HashSet<>(Thread.getAllStackTraces().keySet());
        HttpServer server = HttpServer.create(addr, config.backlog());
        AgentService s;
        try {
            s = new AgentService(gm, config, server);
        } catch (RuntimeException e) {
            server.stop(0);
            throw e;
        }
        s.begin();
        s.nameServerThreads(before);
        return s;
    }

    /** {@code gm-AGENT-http-PORT}: the prefix of every thread of this service. */
    static String threadPrefix(GoalManagerImpl gm, int port) {
        return "gm-" + gm.getAgentName() + "-http-" + port;
    }

    /**
     * The JDK server starts its dispatcher and timer threads with fixed names ({@code HTTP-Dispatcher},
     * {@code idle-timeout-task}); they get this service's prefix so that a thread dump tells whose they
     * are. Only threads that appeared while this server started are renamed.
     */
    private void nameServerThreads(Set<Thread> before) {
        String prefix = threadPrefix(gm, port);
        for (Thread t : Thread.getAllStackTraces().keySet()) {
            if (before.contains(t)) {
                continue;
            }
            switch (t.getName()) {
                case "HTTP-Dispatcher" -> t.setName(prefix + "-dispatcher");
                case "idle-timeout-task" -> t.setName(prefix + "-idle-timer");
                case "req-rsp-timeout-task" -> t.setName(prefix + "-timeout-timer");
                default -> {
                }
            }
        }
    }

    private void begin() {
        gm.addGoalListener(goalListener);
        gm.getEnvironment().addListener(events);
        gm.getStateMachine().addListener(events);
        server.createContext("/", handler);
        server.setExecutor(pool);
        server.start();
        LOG.debug("serving {} on {}", gm.getAgentName(), getUrl());
    }

    /** The port the service listens on (the chosen one when started with port 0). */
    public int getPort() {
        return port;
    }

    /** The bound address. */
    public InetSocketAddress getAddress() {
        return server.getAddress();
    }

    /** {@code http://HOST:PORT}, for clients. */
    public String getUrl() {
        InetAddress a = server.getAddress().getAddress();
        String host = a.getHostAddress();
        if (host.contains(":")) {
            host = "[" + host + "]";
        }
        return "http://" + host + ":" + port;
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
        server.stop(0);
        pool.shutdown(1_000);
        timer.shutdownNow();
        try {
            timer.awaitTermination(1, TimeUnit.SECONDS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        LOG.debug("stopped {}", getUrl());
    }
}
