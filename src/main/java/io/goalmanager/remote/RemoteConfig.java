package io.goalmanager.remote;

import java.nio.file.Path;
import java.util.Objects;

/**
 * Settings of the {@link RemoteServer}, where components in other processes attach: address,
 * token, TLS, and how soon a silent connection is given up. Immutable; make one with
 * {@link #builder()}.
 */
public final class RemoteConfig {
    private final String host;
    private final int port;
    private final String token;
    private final Path certChain;
    private final Path privateKey;
    private final long keepAliveMillis;
    private final long keepAliveTimeoutMillis;
    private final int maxComponents;

    private RemoteConfig(Builder b) {
        this.host = b.host;
        this.port = b.port;
        this.token = b.token;
        this.certChain = b.certChain;
        this.privateKey = b.privateKey;
        this.keepAliveMillis = b.keepAliveMillis;
        this.keepAliveTimeoutMillis = b.keepAliveTimeoutMillis;
        this.maxComponents = b.maxComponents;
    }

    /** The defaults: 127.0.0.1, an ephemeral port, no token, no TLS. */
    public static Builder builder() {
        return new Builder();
    }

    /** Address to bind (default {@code 127.0.0.1}: only components on this machine). */
    public String host() {
        return host;
    }

    /** Port to bind; 0 picks a free one ({@link RemoteServer#getPort()} tells which). */
    public int port() {
        return port;
    }

    /** The bearer token components must send, or null for none. */
    public String token() {
        return token;
    }

    /** PEM certificate chain for TLS, or null for plaintext. */
    public Path certChain() {
        return certChain;
    }

    /** PEM private key (PKCS#8) of {@link #certChain()}, or null. */
    public Path privateKey() {
        return privateKey;
    }

    /** True when the server speaks TLS. */
    public boolean tls() {
        return certChain != null;
    }

    /** How often a quiet connection is pinged (default 5 s). */
    public long keepAliveMillis() {
        return keepAliveMillis;
    }

    /** How long a ping may go unanswered before the component counts as gone (default 5 s). */
    public long keepAliveTimeoutMillis() {
        return keepAliveTimeoutMillis;
    }

    /** Components attached at once (default 256); more are refused. */
    public int maxComponents() {
        return maxComponents;
    }

    /** Builds a {@link RemoteConfig}. */
    public static final class Builder {
        private String host = "127.0.0.1";
        private int port;
        private String token;
        private Path certChain;
        private Path privateKey;
        private long keepAliveMillis = 5_000;
        private long keepAliveTimeoutMillis = 5_000;
        private int maxComponents = 256;

        private Builder() {
        }

        public Builder host(String host) {
            this.host = Objects.requireNonNull(host, "host");
            return this;
        }

        public Builder port(int port) {
            if (port < 0 || port > 65535) {
                throw new IllegalArgumentException("port must be 0..65535, got " + port);
            }
            this.port = port;
            return this;
        }

        /** Components must send {@code authorization: Bearer TOKEN}; null or empty for none. */
        public Builder token(String token) {
            this.token = token == null || token.isEmpty() ? null : token;
            return this;
        }

        /** TLS with this certificate chain and private key (both PEM files); nulls for plaintext. */
        public Builder tls(Path certChain, Path privateKey) {
            if ((certChain == null) != (privateKey == null)) {
                throw new IllegalArgumentException("TLS needs both a certificate chain and its private key");
            }
            this.certChain = certChain;
            this.privateKey = privateKey;
            return this;
        }

        public Builder keepAlive(long pingMillis, long timeoutMillis) {
            if (pingMillis <= 0 || timeoutMillis <= 0) {
                throw new IllegalArgumentException("keep-alive times must be positive");
            }
            this.keepAliveMillis = pingMillis;
            this.keepAliveTimeoutMillis = timeoutMillis;
            return this;
        }

        public Builder maxComponents(int n) {
            if (n < 1) {
                throw new IllegalArgumentException("maxComponents must be at least 1");
            }
            this.maxComponents = n;
            return this;
        }

        public RemoteConfig build() {
            return new RemoteConfig(this);
        }
    }
}
