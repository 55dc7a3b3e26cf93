package io.goalmanager.service;

import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import com.sun.net.httpserver.HttpExchange;
import com.sun.net.httpserver.HttpHandler;
import org.apache.logging.log4j.LogManager;
import org.apache.logging.log4j.Logger;
import org.apache.logging.log4j.ThreadContext;

import java.io.IOException;
import java.nio.channels.ClosedByInterruptException;
import java.nio.charset.StandardCharsets;
import java.security.MessageDigest;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * The one handler of the server: checks the token, finds the route (404 for an unknown path, 405 with
 * {@code Allow} for a known path and the wrong method), runs the endpoint and turns failures into
 * {@code {"error": "..."}} answers.
 */
final class ApiHandler implements HttpHandler {
    private static final Logger LOG = LogManager.getLogger(ApiHandler.class);

    /** An endpoint: the request and the path segments matched by {@code *}. */
    @FunctionalInterface
    interface Endpoint {
        void handle(Request r, List<String> args) throws IOException;
    }

    private record Route(String pattern, String[] segments, Map<String, Endpoint> methods) {
        String allow() {
            List<String> m = new ArrayList<>(methods.keySet());
            m.add("OPTIONS");
            return String.join(", ", m);
        }
    }

    private final ServiceContext ctx;
    private final List<Route> routes = new ArrayList<>();
    private final byte[] token;
    private volatile boolean draining;

    ApiHandler(ServiceContext ctx, GoalEndpoints goals, BeliefEndpoints beliefs, DatabaseEndpoints db, EventHub events) {
        this.ctx = ctx;
        String t = ctx.config().token();
        this.token = t == null ? null : ("Bearer " + t).getBytes(StandardCharsets.UTF_8);
        route("/", "GET", this::index);
        route("/goals", "GET", goals::list, "POST", goals::submit);
        route("/goals/*", "GET", goals::get);
        route("/goals/*/context", "GET", goals::context);
        route("/goals/*/cancel", "POST", (r, a) -> goals.control(r, a, "cancel"));
        route("/goals/*/suspend", "POST", (r, a) -> goals.control(r, a, "suspend"));
        route("/goals/*/resume", "POST", (r, a) -> goals.control(r, a, "resume"));
        route("/actions", "GET", db::actions);
        route("/scripts", "POST", db::load);
        route("/beliefs", "GET", beliefs::query, "POST", beliefs::change);
        route("/beliefs/facts", "GET", beliefs::facts);
        route("/events", "GET", (r, a) -> events.subscribe(r));
    }

    private void route(String pattern, String method, Endpoint e) {
        Map<String, Endpoint> m = new LinkedHashMap<>();
        m.put(method, e);
        routes.add(new Route(pattern, split(pattern), m));
    }

    private void route(String pattern, String method1, Endpoint e1, String method2, Endpoint e2) {
        Map<String, Endpoint> m = new LinkedHashMap<>();
        m.put(method1, e1);
        m.put(method2, e2);
        routes.add(new Route(pattern, split(pattern), m));
    }

    private static String[] split(String path) {
        return path.equals("/") ? new String[0] : path.substring(1).split("/", -1);
    }

    /** From now on every request gets 503: the service is stopping. Streams and long polls go on. */
    void drain() {
        draining = true;
    }

    @Override
    public void handle(HttpExchange ex) {
        Request r = new Request(ex, ctx);
        if (!r.hasBody()) {
            ctx.pool().clearDeadline(); // the whole request is in: no more reading to time out
        }
        try {
            if (draining) {
                throw new ApiError(503, "the service is stopping", Map.of("Connection", "close"));
            }
            authorize(r);
            r.checkQuery();
            List<String> args = new ArrayList<>();
            Route route = match(r.path(), args);
            if (route == null) {
                throw ApiError.notFound("no such path: " + r.path());
            }
            Endpoint e = route.methods().get(r.method());
            if (e == null) {
                if (r.method().equals("OPTIONS")) {
                    r.send(204, null, new byte[0], Map.of("Allow", route.allow()));
                    return;
                }
                throw new ApiError(405, r.method() + " is not allowed on " + route.pattern().replace("*", "{id}")
                        + " (allowed: " + route.allow() + ")", Map.of("Allow", route.allow()));
            }
            e.handle(r, args);
        } catch (ApiError e) {
            r.error(e);
        } catch (ClosedByInterruptException e) {
            r.abort(408, "client too slow: request not received within " + ctx.config().requestTimeoutMillis() + " ms");
        } catch (IOException e) {
            r.abort(400, "reading the request failed: " + e);
        } catch (RuntimeException | StackOverflowError e) {
            LOG.error("{} {} failed", r.method(), ex.getRequestURI(), e);
            r.error(new ApiError(500, "internal error: " + e));
        } finally {
            ThreadContext.remove("goal");
        }
    }

    private void authorize(Request r) {
        if (token == null) {
            return;
        }
        String h = r.exchange().getRequestHeaders().getFirst("Authorization");
        Map<String, String> challenge = Map.of("WWW-Authenticate", "Bearer realm=\"goal-manager\"");
        if (h == null) {
            throw new ApiError(401, "missing Authorization: Bearer token", challenge);
        }
        // constant time: the comparison must not tell how much of a guess was right
        if (!MessageDigest.isEqual(token, h.trim().getBytes(StandardCharsets.UTF_8))) {
            throw new ApiError(401, "wrong bearer token", challenge);
        }
    }

    private Route match(String path, List<String> args) {
        String[] segs = split(path);
        for (Route route : routes) {
            if (route.segments().length != segs.length) {
                continue;
            }
            List<String> found = new ArrayList<>();
            boolean ok = true;
            for (int i = 0; i < segs.length && ok; i++) {
                String p = route.segments()[i];
                if (p.equals("*")) {
                    found.add(segs[i]);
                } else {
                    ok = p.equals(segs[i]);
                }
            }
            if (ok) {
                args.addAll(found);
                return route;
            }
        }
        return null;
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
