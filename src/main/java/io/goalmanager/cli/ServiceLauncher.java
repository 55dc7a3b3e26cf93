package io.goalmanager.cli;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.Options;
import io.goalmanager.service.AgentService;
import io.goalmanager.service.ServiceConfig;

import java.io.IOException;
import java.io.PrintStream;
import java.util.concurrent.CountDownLatch;

/** Starts the long-running parts: the HTTP API and the editor. */
final class ServiceLauncher {
    /** Environment variable holding the bearer token when {@code -token} is not given (keeps it out of process lists). */
    static final String TOKEN_ENV = Options.TOKEN_ENV;

    private ServiceLauncher() {
    }

    /**
     * Checks {@code -allowhost} and {@code -alloworigin} as the HTTP API will read them, so that a bad
     * one is a usage error before anything starts. Here and not in {@link Options}: the options are
     * below the service layer.
     */
    static void checkFlags(Options o) {
        ServiceConfig.Builder check = ServiceConfig.builder();
        try {
            o.allowHosts().forEach(check::allowHost);
            o.allowOrigins().forEach(check::allowOrigin);
        } catch (IllegalArgumentException e) {
            throw new Options.UsageException(e.getMessage().replace("allowed host", "-allowhost")
                    .replace("allowed origin", "-alloworigin"));
        }
    }

    /** The HTTP server when {@code -port} is given, else null. Says on stderr where it listens. */
    static AgentService start(GoalManagerImpl gm, Options o, PrintStream err) throws IOException {
        if (o.port() == null) {
            return null;
        }
        String token = o.token() != null ? o.token() : System.getenv(TOKEN_ENV);
        if (token != null && token.isBlank()) {
            // reported like a port that cannot be bound: a message and exit code 2
            throw new IOException(TOKEN_ENV + " is set but empty: an empty token would leave the HTTP API open"
                    + " (unset it for no token)");
        }
        ServiceConfig.Builder b;
        try {
            b = ServiceConfig.builder().host(o.host()).port(o.port()).token(token).allowScripts(o.allowScripts());
        } catch (IllegalArgumentException e) {
            throw new IOException("-port " + o.port() + ": " + e.getMessage(), e);
        }
        o.allowHosts().forEach(b::allowHost); // checked by checkFlags
        o.allowOrigins().forEach(b::allowOrigin);
        ServiceConfig config = b.build();
        AgentService s;
        try {
            s = AgentService.start(gm, config);
        } catch (IOException e) {
            throw new IOException("cannot serve on " + o.host() + ":" + o.port() + ": " + e.getMessage(), e);
        }
        err.println("goal-manager: serving the HTTP API on " + s.getUrl()
                + (config.token() == null ? "" : " (bearer token required)")
                + (config.allowScripts() ? " (POST /scripts enabled)" : ""));
        if (config.token() == null && !s.getAddress().getAddress().isLoopbackAddress()) {
            err.println("goal-manager: warning: " + s.getUrl() + " is reachable from other hosts and needs no token:"
                    + " anyone who can connect can run goals (give -token)");
        }
        if (config.allowedHosts().contains("*") || config.allowedOrigins().contains("*")) {
            err.println("goal-manager: warning: -allowhost '*' or -alloworigin '*' lets web pages in any browser that"
                    + " reaches " + s.getUrl() + " use the API (DNS rebinding, cross-site requests)");
        }
        err.flush();
        return s;
    }

    /**
     * Opens the editor window ({@code -editor}); closing it counts {@code stop} down, which ends the
     * process. False (with a message) when there is no display.
     */
    static boolean openEditor(GoalManagerImpl gm, Options o, CountDownLatch stop) {
        if (java.awt.GraphicsEnvironment.isHeadless()) {
            System.err.println("goal-manager: -editor needs a display (DISPLAY is not set, or java.awt.headless is on)");
            return false;
        }
        try {
            io.goalmanager.editor.GoalManagerEditor.open(gm, stop::countDown);
            return true;
        } catch (java.awt.HeadlessException | java.awt.AWTError e) {
            System.err.println("goal-manager: cannot open the editor: " + e.getMessage());
            return false;
        }
    }
}
