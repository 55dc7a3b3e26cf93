package io.goalmanager.cli;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.Options;
import io.goalmanager.remote.RemoteServer;

import java.io.PrintStream;

/** Tells on stderr where remote components attach ({@code -grpcport}), and what is unsafe about it. */
final class RemoteLauncher {
    private RemoteLauncher() {
    }

    static void announce(GoalManagerImpl gm, Options o, PrintStream err) {
        RemoteServer r = gm.getRemoteServer();
        if (r == null) {
            for (String f : o.grpcFlagsGiven()) {
                err.println("goal-manager: " + f + " has no effect without -grpcport");
            }
            return;
        }
        String where = r.getConfig().host() + ":" + r.getPort();
        err.println("goal-manager: serving remote components (gRPC) on " + where
                + (r.getConfig().tls() ? " (TLS)" : "") + (r.getConfig().token() == null ? "" : " (bearer token required)"));
        if (r.getConfig().token() == null && !r.getAddress().getAddress().isLoopbackAddress()) {
            err.println("goal-manager: warning: remote components can attach to " + where + " from other hosts without"
                    + " a token: anyone who can connect can add actions (give -token)");
        }
        err.flush();
    }
}
