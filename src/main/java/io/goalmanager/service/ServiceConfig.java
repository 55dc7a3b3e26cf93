package io.goalmanager.service;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Objects;

/**
 * Settings of the {@link AgentService}: where it listens, who may call it, and the limits that keep
 * one misbehaving client from hurting the others. Immutable; make one with {@link #builder()}.
 */
public final class ServiceConfig {
    /** Largest request body accepted ({@code docs/semantics.md#http}): 1 MiB. */
    public static final int DEFAULT_MAX_BODY_BYTES = 1 << 20;

    private final String host;
    private final int port;
    private final String token;
    private final boolean allowScripts;
    private final List<String> allowedHosts;
    private final List<String> allowedOrigins;
    private final int workerThreads;
    private final int maxConnections;
    private final long idleTimeoutMillis;
    private final int backlog;
    private final int maxBodyBytes;
    private final long requestTimeoutMillis;
    private final long writeTimeoutMillis;
    private final long maxWaitMillis;
    private final int eventQueueCapacity;
    private final int eventQueueBytes;
    private final int maxEventSubscribers;
    private final long heartbeatMillis;
    private final long stopGraceMillis;
    private final boolean accessLog;

    private ServiceConfig(Builder b) {
        this.host = b.host;
        this.port = b.port;
        this.token = b.token;
        this.allowScripts = b.allowScripts;
        this.allowedHosts = List.copyOf(b.allowedHosts);
        this.allowedOrigins = List.copyOf(b.allowedOrigins);
        this.workerThreads = b.workerThreads;
        this.maxConnections = b.maxConnections;
        this.idleTimeoutMillis = b.idleTimeoutMillis;
        this.backlog = b.backlog;
        this.maxBodyBytes = b.maxBodyBytes;
        this.requestTimeoutMillis = b.requestTimeoutMillis;
        this.writeTimeoutMillis = b.writeTimeoutMillis;
        this.maxWaitMillis = b.maxWaitMillis;
        this.eventQueueCapacity = b.eventQueueCapacity;
        this.eventQueueBytes = b.eventQueueBytes;
        this.maxEventSubscribers = b.maxEventSubscribers;
        this.heartbeatMillis = b.heartbeatMillis;
        this.stopGraceMillis = b.stopGraceMillis;
        this.accessLog = b.accessLog;
    }

    /** A builder with the defaults: 127.0.0.1, an ephemeral port, no token, no script loading. */
    public static Builder builder() {
        return new Builder();
    }

    /** Address to bind (default {@code 127.0.0.1}: only local clients). */
    public String host() {
        return host;
    }

    /** Port to bind; 0 picks a free one ({@link AgentService#getPort()} tells which). */
    public int port() {
        return port;
    }

    /** The bearer token every request must carry, or null for none. */
    public String token() {
        return token;
    }

    /** Whether {@code POST /scripts} may load scripts (off by default: it runs code sent over the network). */
    public boolean allowScripts() {
        return allowScripts;
    }

    /**
     * Host names (and {@code name:port}) accepted in the {@code Host} header besides the service's own
     * address; {@code *} accepts any (docs/service.md, "Who can reach the API").
     */
    public List<String> allowedHosts() {
        return allowedHosts;
    }

    /**
     * Web origins ({@code http://ui.local:3000}) whose pages may call the API (they get CORS headers);
     * {@code *} allows every page. Requests with another {@code Origin} than the service's own get 403.
     */
    public List<String> allowedOrigins() {
        return allowedOrigins;
    }

    /**
     * Threads running request handlers (default 16). Reading and writing is non-blocking, so slow
     * clients, parked long polls and event streams hold none of them.
     */
    public int workerThreads() {
        return workerThreads;
    }

    /** Open connections at most (default 1024); beyond, new connections wait in the backlog. */
    public int maxConnections() {
        return maxConnections;
    }

    /** A connection with no request and no traffic for this long is closed (default 30 s). */
    public long idleTimeoutMillis() {
        return idleTimeoutMillis;
    }

    /** Connections the operating system queues before the server accepts them. */
    public int backlog() {
        return backlog;
    }

    /** Largest request body in bytes (default 1 MiB); larger ones get 413. */
    public int maxBodyBytes() {
        return maxBodyBytes;
    }

    /** Time a client has to send its request line and headers, and then its body, once it started (default 10 s each). */
    public long requestTimeoutMillis() {
        return requestTimeoutMillis;
    }

    /** Time one write of a response may wait for a client that does not read (default 10 s); then the connection is closed. */
    public long writeTimeoutMillis() {
        return writeTimeoutMillis;
    }

    /** Upper bound of {@code ?wait=MS} (default 5 minutes); longer waits are shortened to it. */
    public long maxWaitMillis() {
        return maxWaitMillis;
    }

    /** Events queued for one {@code /events} subscriber before it is disconnected as too slow (default 10,000). */
    public int eventQueueCapacity() {
        return eventQueueCapacity;
    }

    /**
     * Bytes of events queued for one {@code /events} subscriber before it is disconnected as too slow
     * (default 1 MiB; a single larger event is still queued when the queue is empty).
     */
    public int eventQueueBytes() {
        return eventQueueBytes;
    }

    /**
     * Concurrent {@code /events} subscribers (default 256); more get 503. An idle subscriber holds no
     * thread, only its connection and its queue, so memory bounds this: at most
     * {@code maxEventSubscribers * eventQueueBytes} of queued events.
     */
    public int maxEventSubscribers() {
        return maxEventSubscribers;
    }

    /** Interval of the keep-alive comment on event streams (default 15 s). */
    public long heartbeatMillis() {
        return heartbeatMillis;
    }

    /** Time {@link AgentService#close()} gives responses in flight to finish (default 1 s). */
    public long stopGraceMillis() {
        return stopGraceMillis;
    }

    /** Whether every request is logged (logger {@code io.goalmanager.service.access}, stderr by default). */
    public boolean accessLog() {
        return accessLog;
    }

    /** Builds a {@link ServiceConfig}; every setter checks its value. */
    public static final class Builder {
        private String host = "127.0.0.1";
        private int port;
        private String token;
        private boolean allowScripts;
        private final List<String> allowedHosts = new ArrayList<>();
        private final List<String> allowedOrigins = new ArrayList<>();
        private int workerThreads = 16;
        private int maxConnections = 1024;
        private long idleTimeoutMillis = 30_000;
        private int backlog = 512;
        private int maxBodyBytes = DEFAULT_MAX_BODY_BYTES;
        private long requestTimeoutMillis = 10_000;
        private long writeTimeoutMillis = 10_000;
        private long maxWaitMillis = 300_000;
        private int eventQueueCapacity = 10_000;
        private int eventQueueBytes = 1 << 20;
        private int maxEventSubscribers = 256;
        private long heartbeatMillis = 15_000;
        private long stopGraceMillis = 1_000;
        private boolean accessLog = true;

        private Builder() {
        }

        /** Address to bind: {@code 127.0.0.1} (default), {@code 0.0.0.0} for every interface, or a host name. */
        public Builder host(String host) {
            this.host = Objects.requireNonNull(host, "host");
            return this;
        }

        /** Port to bind, 0 for a free one (default). */
        public Builder port(int port) {
            if (port < 0 || port > 65535) {
                throw new IllegalArgumentException("port " + port + " is not between 0 and 65535");
            }
            this.port = port;
            return this;
        }

        /**
         * The bearer token every request must carry; null: none. An empty or blank token is refused:
         * it would look like protection and be none.
         */
        public Builder token(String token) {
            if (token != null && token.isBlank()) {
                throw new IllegalArgumentException("the token must not be empty or blank (leave it out for no token)");
            }
            this.token = token;
            return this;
        }

        /**
         * Accepts this host name in the {@code Host} header ({@code robot1.local}, {@code robot1.local:8080}
         * for that port only, or {@code *} for any host). Repeatable.
         */
        public Builder allowHost(String host) {
            String h = Objects.requireNonNull(host, "host").trim().toLowerCase(Locale.ROOT);
            if (h.isEmpty() || h.contains("/") || h.chars().anyMatch(c -> c <= ' ')) {
                throw new IllegalArgumentException("allowed host '" + host + "' must be a host name, NAME:PORT or *");
            }
            allowedHosts.add(h);
            return this;
        }

        /**
         * Lets pages of this web origin call the API ({@code http://ui.local:3000}: scheme, host and
         * port, no path; {@code null} for pages without an origin; {@code *} for every page). Repeatable.
         */
        public Builder allowOrigin(String origin) {
            String o = Objects.requireNonNull(origin, "origin").trim().toLowerCase(Locale.ROOT);
            while (o.endsWith("/")) {
                o = o.substring(0, o.length() - 1);
            }
            if (!o.equals("*") && !o.equals("null") && !o.matches("[a-z][a-z0-9+.-]*://[^/\\s]+")) {
                throw new IllegalArgumentException("allowed origin '" + origin
                        + "' must be SCHEME://HOST[:PORT] (e.g. http://ui.local:3000), null or *");
            }
            allowedOrigins.add(o);
            return this;
        }
        /** Whether {@code POST /scripts} loads scripts (default false: 403). */
        public Builder allowScripts(boolean allow) {
            this.allowScripts = allow;
            return this;
        }

        /** Threads serving requests (default 16). */
        public Builder workerThreads(int n) {
            this.workerThreads = positive(n, "workerThreads");
            return this;
        }

        /** Open connections at most (default 1024). */
        public Builder maxConnections(int n) {
            this.maxConnections = positive(n, "maxConnections");
            return this;
        }

        /** Idle time after which a connection without a request is closed (default 30 s). */
        public Builder idleTimeoutMillis(long ms) {
            this.idleTimeoutMillis = positive(ms, "idleTimeoutMillis");
            return this;
        }

        /** Pending connections the operating system queues (default 512). */
        public Builder backlog(int n) {
            this.backlog = positive(n, "backlog");
            return this;
        }

        /** Largest request body (default 1 MiB). */
        public Builder maxBodyBytes(int n) {
            this.maxBodyBytes = positive(n, "maxBodyBytes");
            return this;
        }

        /** Time to receive a request's headers once its first byte came, and then its body (default 10 s). */
        public Builder requestTimeoutMillis(long ms) {
            this.requestTimeoutMillis = positive(ms, "requestTimeoutMillis");
            return this;
        }

        /** Time one write of an answer may block (default 10 s). */
        public Builder writeTimeoutMillis(long ms) {
            this.writeTimeoutMillis = positive(ms, "writeTimeoutMillis");
            return this;
        }

        /** Longest {@code ?wait=} (default 5 minutes). */
        public Builder maxWaitMillis(long ms) {
            this.maxWaitMillis = positive(ms, "maxWaitMillis");
            return this;
        }

        /** Events queued per subscriber before it is disconnected (default 10,000). */
        public Builder eventQueueCapacity(int n) {
            this.eventQueueCapacity = positive(n, "eventQueueCapacity");
            return this;
        }

        /** Bytes of events queued per subscriber before it is disconnected (default 1 MiB). */
        public Builder eventQueueBytes(int n) {
            this.eventQueueBytes = positive(n, "eventQueueBytes");
            return this;
        }

        /** Concurrent event streams (default 256). */
        public Builder maxEventSubscribers(int n) {
            this.maxEventSubscribers = positive(n, "maxEventSubscribers");
            return this;
        }

        /** Interval of keep-alive comments on event streams (default 15 s). */
        public Builder heartbeatMillis(long ms) {
            this.heartbeatMillis = positive(ms, "heartbeatMillis");
            return this;
        }

        /** Time {@code close()} gives answers in flight (default 1 s). */
        public Builder stopGraceMillis(long ms) {
            if (ms < 0) {
                throw new IllegalArgumentException("stopGraceMillis must not be negative");
            }
            this.stopGraceMillis = ms;
            return this;
        }

        /** Whether every request is logged (default true). */
        public Builder accessLog(boolean on) {
            this.accessLog = on;
            return this;
        }

        /** The settings. */
        public ServiceConfig build() {
            return new ServiceConfig(this);
        }

        private static int positive(int n, String what) {
            if (n <= 0) {
                throw new IllegalArgumentException(what + " must be positive, got " + n);
            }
            return n;
        }

        private static long positive(long n, String what) {
            if (n <= 0) {
                throw new IllegalArgumentException(what + " must be positive, got " + n);
            }
            return n;
        }
    }
}
