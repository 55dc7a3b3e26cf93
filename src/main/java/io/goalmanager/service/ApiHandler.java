package io.goalmanager.service;

import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.apache.logging.log4j.LogManager;
import org.apache.logging.log4j.Logger;
import org.apache.logging.log4j.ThreadContext;
import org.eclipse.jetty.server.Handler;
import org.eclipse.jetty.server.Response;
import org.eclipse.jetty.util.Callback;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.security.MessageDigest;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * The one handler of the server. In order: 503 while stopping; 403 for a foreign {@code Host} or
 * {@code Origin} ({@link OriginPolicy}); CORS preflights of allowed origins; the token (401); the
 * route (404, or 405 with {@code Allow}); the body's media type (415); the body, read without holding
 * a thread (413, 408); then the endpoint, whose failures become {@code {"error": "..."}} answers.
 *
 * <p>The handler never blocks, so Jetty runs it on the thread that read the request (its selector)
 * instead of handing every request to a worker: on two cores, a thread hand-off costs more than a
 * goal's submission. The checks, the answers and the endpoints that take microseconds (submitting a
 * goal with a small body, reading one goal, parking a long poll) run right there; every other endpoint
 * (belief queries, scripts, lists, the context tree, the event stream, large bodies) is handed to the
 * worker threads, where it may take its time.
 */
final class ApiHandler extends Handler.Abstract {
    /** Bodies up to this size are handled on the selector; larger ones (up to the body limit) on a worker. */
    static final int INLINE_BODY_BYTES = 4096;
    private static final Logger LOG = LogManager.getLogger(ApiHandler.class);
    /** Media type of JSON bodies. */
    static final String JSON_TYPE = "application/json";
    /** Media type of {@code POST /scripts} bodies: ASL text. Not one a web page may send without asking first. */
    static final String ASL_TYPE = "text/x-asl";

    /** An endpoint: the request and the path segments matched by {@code *}. */
    @FunctionalInterface
    interface Endpoint {
        void handle(Request r, List<String> args) throws IOException;
    }

    /** What a route checks before its body is read ({@code POST /scripts} without -allowscripts: 403). */
    @FunctionalInterface
    interface Gate {
        void check();
    }

    private record Route(String pattern, String[] segments, Map<String, Endpoint> methods, String bodyType, Gate gate,
                         Set<String> inline) {
        String allow() {
            List<String> m = new ArrayList<>(methods.keySet());
            m.add("OPTIONS");
            return String.join(", ", m);
        }
    }

    private final ServiceContext ctx;
    private final OriginPolicy origins;
    private final List<Route> routes = new ArrayList<>();
    private final byte[] token;
    private volatile boolean draining;

    ApiHandler(ServiceContext ctx, OriginPolicy origins, GoalEndpoints goals, BeliefEndpoints beliefs,
               DatabaseEndpoints db, EventHub events) {
        super(InvocationType.NON_BLOCKING);
        this.ctx = ctx;
        this.origins = origins;
        String t = ctx.config().token();
        this.token = t == null ? null : ("Bearer " + t).getBytes(StandardCharsets.UTF_8);
        route("/", "GET", this::index);
        route("/goals", "GET", goals::list, "POST", goals::submit);
        inline("/goals", "POST");
        route("/goals/*", "GET", goals::get);
        inline("/goals/*", "GET");
        route("/goals/*/context", "GET", goals::context);
        route("/goals/*/cancel", "POST", (r, a) -> goals.control(r, a, "cancel"));
        route("/goals/*/suspend", "POST", (r, a) -> goals.control(r, a, "suspend"));
        route("/goals/*/resume", "POST", (r, a) -> goals.control(r, a, "resume"));
        route("/actions", "GET", db::actions);
        Map<String, Endpoint> scripts = new LinkedHashMap<>();
        scripts.put("POST", db::load);
        routes.add(new Route("/scripts", split("/scripts"), scripts, ASL_TYPE, db::checkScriptsAllowed, new HashSet<>()));
        route("/beliefs", "GET", beliefs::query, "POST", beliefs::change);
        route("/beliefs/facts", "GET", beliefs::facts);
        route("/events", "GET", (r, a) -> events.subscribe(r));
    }

    private void route(String pattern, String method, Endpoint e) {
        Map<String, Endpoint> m = new LinkedHashMap<>();
        m.put(method, e);
        routes.add(new Route(pattern, split(pattern), m, JSON_TYPE, null, new HashSet<>()));
    }

    /** Marks an endpoint as quick and never blocking: it runs on the thread that read its request. */
    private void inline(String pattern, String method) {
        for (Route r : routes) {
            if (r.pattern().equals(pattern)) {
                r.inline().add(method);
            }
        }
    }

    private void route(String pattern, String method1, Endpoint e1, String method2, Endpoint e2) {
        Map<String, Endpoint> m = new LinkedHashMap<>();
        m.put(method1, e1);
        m.put(method2, e2);
        routes.add(new Route(pattern, split(pattern), m, JSON_TYPE, null, new HashSet<>()));
    }

    private static String[] split(String path) {
        return path.equals("/") ? new String[0] : path.substring(1).split("/", -1);
    }

    /** From now on every request gets 503: the service is stopping. Streams and long polls go on. */
    void drain() {
        draining = true;
    }

    @Override
    public boolean handle(org.eclipse.jetty.server.Request request, Response response, Callback callback) {
        Request r = new Request(request, response, callback, ctx);
        try {
            if (draining) {
                throw new ApiError(503, "the service is stopping", Map.of("Connection", "close"));
            }
            String refused = origins.checkHost(r.host());
            if (refused == null) {
                refused = origins.checkOrigin(r.origin());
            }
            if (refused != null) {
                throw new ApiError(403, refused);
            }
            String origin = r.origin();
            boolean cors = origins.corsAllowed(origin);
            if (cors) {
                r.responseHeader("Access-Control-Allow-Origin", origin);
                r.responseHeader("Vary", "Origin");
            }
            List<String> args = new ArrayList<>(1);
            Route route = match(r.path(), args);
            if (cors && route != null && r.method().equals("OPTIONS") && r.preflightMethod() != null) {
                preflight(r, route); // a browser asks before it sends: no token in the question
                return true;
            }
            authorize(r);
            r.checkQuery();
            if (route == null) {
                throw ApiError.notFound("no such path: " + r.path());
            }
            Endpoint e = route.methods().get(r.method());
            if (e == null) {
                if (r.method().equals("OPTIONS")) {
                    r.send(204, null, new byte[0], Map.of("Allow", route.allow()));
                    return true;
                }
                throw new ApiError(405, r.method() + " is not allowed on " + route.pattern().replace("*", "{id}")
                        + " (allowed: " + route.allow() + ")", Map.of("Allow", route.allow()));
            }
            if (route.gate() != null) {
                route.gate().check();
            }
            checkMediaType(r, route);
            boolean inline = route.inline().contains(r.method()) && r.framing().atMost(INLINE_BODY_BYTES);
            Runnable work = inline ? () -> run(r, e, args) : () -> dispatch(r, e, args);
            if (r.framing().present()) {
                r.readBody(work);
            } else {
                work.run();
            }
        } catch (ApiError x) {
            r.refuse(x); // found before the body was read
        } catch (RuntimeException | StackOverflowError x) {
            internalError(r, x);
        }
        return true;
    }

    /** Runs an endpoint on a worker thread: it may block or take long. */
    private void dispatch(Request r, Endpoint e, List<String> args) {
        if (!ctx.dispatch(() -> run(r, e, args))) {
            r.error(new ApiError(503, "the service is stopping", Map.of("Connection", "close")));
        }
    }

    /** Runs an endpoint (on a Jetty thread; after its body arrived) and answers its failures. */
    private void run(Request r, Endpoint e, List<String> args) {
        try {
            e.handle(r, args);
        } catch (ApiError x) {
            r.error(x);
        } catch (IOException x) {
            r.abort(400, "reading the request failed: " + x);
        } catch (RuntimeException | StackOverflowError x) {
            internalError(r, x);
        } finally {
            // a tag set by the endpoint, or by the goal layer on this thread, must not stay on it
            if (ThreadContext.containsKey("goal")) {
                ThreadContext.remove("goal");
            }
        }
    }

    private static void internalError(Request r, Throwable x) {
        r.tagThread();
        try {
            LOG.error("{} {} failed", r.method(), r.path(), x);
        } finally {
            ThreadContext.remove("goal");
        }
        r.error(new ApiError(500, "internal error: " + x));
    }

    /**
     * Bodies are JSON ({@code /scripts}: ASL text) and say so. A web page can send {@code text/plain},
     * forms and multipart to any address without asking; a JSON body it can send only after a CORS
     * preflight, which this service answers only for allowed origins. A bodiless POST (cancel) needs
     * no type, but one that names another type is refused as well.
     */
    private static void checkMediaType(Request r, Route route) {
        if (!r.method().equals("POST") && !r.method().equals("PUT")) {
            return;
        }
        String type = r.mediaType();
        if (type == null && !r.framing().present()) {
            return;
        }
        if (route.bodyType().equals(type)) {
            return;
        }
        String want = route.bodyType().equals(ASL_TYPE) ? "ASL text as " + ASL_TYPE : route.bodyType();
        throw new ApiError(415, type == null
                ? "the request body has no Content-Type: send it as " + want
                : "unsupported Content-Type " + type + ": " + route.pattern() + " takes " + want,
                Map.of("Accept-Post", route.bodyType()));
    }

    /** Answers a CORS preflight of an allowed origin: which methods and headers it may use. */
    private static void preflight(Request r, Route route) {
        r.send(204, null, new byte[0], Map.of("Allow", route.allow(),
                "Access-Control-Allow-Methods", route.allow(),
                "Access-Control-Allow-Headers", "Authorization, Content-Type, Last-Event-ID",
                "Access-Control-Max-Age", "600"));
    }

    private void authorize(Request r) {
        if (token == null) {
            return;
        }
        String h = r.authorization();
        Map<String, String> challenge = Map.of("WWW-Authenticate", "Bearer realm=\"goal-manager\"");
        if (h == null) {
            throw new ApiError(401, "missing Authorization: Bearer token", challenge);
        }
        // constant time: the comparison must not tell how much of a guess was right
        if (!MessageDigest.isEqual(token, h.trim().getBytes(StandardCharsets.UTF_8))) {
            throw new ApiError(401, "wrong bearer token", challenge);
        }
    }

    /** The route of {@code path}, its {@code *} segments added to {@code args}; walks the path without splitting it. */
    private Route match(String path, List<String> args) {
        int n = 0;
        if (path.length() > 1) {
            for (int i = 0; i < path.length(); i++) {
                if (path.charAt(i) == '/') {
                    n++;
                }
            }
        }
        for (Route route : routes) {
            if (route.segments().length == n && matches(path, route.segments(), null)) {
                matches(path, route.segments(), args);
                return route;
            }
        }
        return null;
    }

    /** True when {@code path}'s segments are {@code pattern}'s ({@code *}: any); adds the {@code *} ones to {@code args}. */
    private static boolean matches(String path, String[] pattern, List<String> args) {
        int from = 1;
        for (String p : pattern) {
            int end = path.indexOf('/', from);
            if (end < 0) {
                end = path.length();
            }
            if (p.equals("*")) {
                if (args != null) {
                    args.add(path.substring(from, end));
                }
            } else if (end - from != p.length() || !path.startsWith(p, from)) {
                return false;
            }
            from = end + 1;
        }
        return true;
    }

    /** {@code GET /}: what this service is and what it offers. */
    private void index(Request r, List<String> args) {
        ObjectNode n = ctx.json().createObjectNode();
        n.put("service", "goal-manager");
        String v = ApiHandler.class.getPackage().getImplementationVersion();
        n.put("version", v == null ? "development" : v);
        n.put("agent", ctx.gm().getAgentName());
        n.put("scripts", ctx.config().allowScripts());
        ArrayNode eps = n.putArray("endpoints");
        for (Route route : routes) {
            for (String m : route.methods().keySet()) {
                eps.add(m + " " + route.pattern().replace("*", "{id}"));
            }
        }
        r.json(200, n);
    }
}
