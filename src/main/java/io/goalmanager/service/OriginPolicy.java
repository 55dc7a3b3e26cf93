package io.goalmanager.service;

import java.net.Inet6Address;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.NetworkInterface;
import java.net.SocketException;
import java.util.Collections;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;

/**
 * Where requests may come from: the {@code Host} they name and the web page ({@code Origin}) that
 * sent them. A page in a browser on the robot's machine can send requests to the service without
 * being able to read the answers (cross-site requests), or make its own host name point to
 * 127.0.0.1 and then read them too (DNS rebinding). Neither gets through: the {@code Host} must be
 * one of the service's own names and the {@code Origin}, when a browser sends one, the service's own
 * or an allowed one.
 *
 * <p>The service's own names: the bound address; when bound to loopback also {@code localhost},
 * {@code 127.0.0.1} and {@code [::1]}; when bound to every interface ({@code 0.0.0.0}) every address
 * of this machine and {@code localhost}; the {@code -host} name as given; plus
 * {@link ServiceConfig#allowedHosts()}. Ports are not compared for these names (a page cannot choose
 * which port its own host name is reached on, and proxies often drop it); an allowed {@code NAME:PORT}
 * accepts only that port.
 */
final class OriginPolicy {
    private volatile String lastAllowedHost;
    private final int port;
    private final Set<String> ownNames = new LinkedHashSet<>();
    private final Set<String> allowedHostPorts = new LinkedHashSet<>();
    private final boolean anyHost;
    private final Set<String> allowedOrigins;
    private final boolean anyOrigin;

    OriginPolicy(ServiceConfig config, InetSocketAddress bound) {
        this.port = bound.getPort();
        InetAddress a = bound.getAddress();
        ownNames.add(literal(a));
        if (a.isLoopbackAddress() || a.isAnyLocalAddress()) {
            ownNames.add("localhost");
            ownNames.add("127.0.0.1");
            ownNames.add("[::1]");
        }
        if (a.isAnyLocalAddress()) {
            ownNames.addAll(interfaceAddresses());
        }
        ownNames.add(hostName(config.host()));
        boolean any = false;
        for (String h : config.allowedHosts()) {
            if (h.equals("*")) {
                any = true;
            } else if (hasPort(h)) {
                allowedHostPorts.add(h);
            } else {
                ownNames.add(hostName(h));
            }
        }
        this.anyHost = any;
        this.allowedOrigins = new LinkedHashSet<>(config.allowedOrigins());
        this.anyOrigin = allowedOrigins.contains("*");
    }

    /** The names this service answers to, for messages. */
    List<String> names() {
        return List.copyOf(ownNames);
    }

    /** Null when a request naming {@code host} (the Host header; null when absent) is served, else why not. */
    String checkHost(String host) {
        if (host == null || anyHost || hostAllowed(host)) {
            return null;
        }
        return "requests for host '" + host + "' are refused: this service answers to " + String.join(", ", ownNames)
                + " (start it with -allowhost NAME to accept another name)";
    }

    private boolean hostAllowed(String hostHeader) {
        // a client sends the same Host on every request of its connection: the last one accepted is checked first
        String last = lastAllowedHost;
        if (hostHeader.equals(last)) {
            return true;
        }
        String h = hostHeader.trim().toLowerCase(Locale.ROOT);
        boolean ok = allowedHostPorts.contains(h) || ownNames.contains(hostName(h));
        if (ok) {
            lastAllowedHost = hostHeader;
        }
        return ok;
    }

    /** Null when a request with this Origin header (null when absent) is served, else why not. */
    String checkOrigin(String origin) {
        if (origin == null || anyOrigin) {
            return null;
        }
        String o = normalizeOrigin(origin);
        if (allowedOrigins.contains(o) || isOwnOrigin(o)) {
            return null;
        }
        return "requests from web pages of " + origin + " are refused"
                + " (start the service with -alloworigin " + origin + " to allow that origin)";
    }

    /** True when pages of this origin were allowed explicitly: their answers carry CORS headers. */
    boolean corsAllowed(String origin) {
        if (origin == null) {
            return false;
        }
        return anyOrigin || allowedOrigins.contains(normalizeOrigin(origin));
    }

    /** {@code http://NAME:PORT} with one of the service's names and its port. */
    private boolean isOwnOrigin(String o) {
        if (!o.startsWith("http://")) {
            return false;
        }
        String hostPort = o.substring("http://".length());
        int p = hasPort(hostPort) ? parsePort(hostPort.substring(hostPort.lastIndexOf(':') + 1)) : 80;
        return p == port && (anyHost || hostAllowed(hostPort));
    }

    private static String normalizeOrigin(String origin) {
        String o = origin.trim().toLowerCase(Locale.ROOT);
        while (o.endsWith("/")) {
            o = o.substring(0, o.length() - 1);
        }
        return o;
    }

    /** True when {@code host} ends in {@code :PORT} (IPv6 literals are bracketed). */
    private static boolean hasPort(String host) {
        if (host.startsWith("[")) {
            int close = host.indexOf(']');
            return close > 0 && host.length() > close + 1 && host.charAt(close + 1) == ':';
        }
        int colon = host.indexOf(':');
        return colon > 0 && colon == host.lastIndexOf(':'); // a bare IPv6 literal has several
    }

    private static int parsePort(String p) {
        try {
            return Integer.parseInt(p);
        } catch (NumberFormatException e) {
            return -1;
        }
    }

    /** The host without its port, lower case; IPv6 literals in brackets, without a zone. */
    static String hostName(String host) {
        String h = host.trim().toLowerCase(Locale.ROOT);
        if (hasPort(h)) {
            h = h.substring(0, h.lastIndexOf(':'));
        }
        if (h.endsWith(".") && h.length() > 1) {
            h = h.substring(0, h.length() - 1); // "localhost." is "localhost"
        }
        if (!h.startsWith("[") && h.indexOf(':') >= 0) {
            h = "[" + h + "]"; // a bare IPv6 literal, as -host ::1 gives it
        }
        int zone = h.indexOf('%');
        if (zone >= 0 && h.startsWith("[")) {
            h = h.substring(0, zone) + "]";
        }
        return h;
    }

    /** An address as it is written in a Host header: {@code 127.0.0.1}, {@code [::1]}. */
    static String literal(InetAddress a) {
        String s = a.getHostAddress();
        if (a instanceof Inet6Address) {
            int zone = s.indexOf('%');
            if (zone >= 0) {
                s = s.substring(0, zone);
            }
            return compressIpv6("[" + s + "]");
        }
        return s;
    }

    /** {@code [0:0:0:0:0:0:0:1]} as clients write it: {@code [::1]}. */
    private static String compressIpv6(String bracketed) {
        try {
            String inner = bracketed.substring(1, bracketed.length() - 1);
            String[] parts = inner.split(":", -1);
            int bestStart = -1;
            int bestLen = 0;
            for (int i = 0; i < parts.length; ) {
                if (parts[i].equals("0")) {
                    int j = i;
                    while (j < parts.length && parts[j].equals("0")) {
                        j++;
                    }
                    if (j - i > bestLen) {
                        bestStart = i;
                        bestLen = j - i;
                    }
                    i = j;
                } else {
                    i++;
                }
            }
            if (bestLen < 2) {
                return bracketed;
            }
            String head = String.join(":", java.util.Arrays.copyOfRange(parts, 0, bestStart));
            String tail = String.join(":", java.util.Arrays.copyOfRange(parts, bestStart + bestLen, parts.length));
            return "[" + head + "::" + tail + "]";
        } catch (RuntimeException e) {
            return bracketed;
        }
    }

    private static Set<String> interfaceAddresses() {
        Set<String> out = new LinkedHashSet<>();
        try {
            for (NetworkInterface ni : Collections.list(NetworkInterface.getNetworkInterfaces())) {
                for (InetAddress a : Collections.list(ni.getInetAddresses())) {
                    out.add(literal(a));
                }
            }
        } catch (SocketException e) {
            // no interface list: only the names given explicitly are accepted
        }
        return out;
    }
}
