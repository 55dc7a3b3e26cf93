package io.goalmanager.cli;

import io.goalmanager.GoalManagerImpl;

import java.io.IOException;
import java.io.PrintStream;
import java.util.concurrent.CountDownLatch;

/** Starts the long-running parts: the HTTP API and the editor. */
final class ServiceLauncher {
    private ServiceLauncher() {
    }

    /** The HTTP server when {@code -port} is given, else null. */
    static AutoCloseable start(GoalManagerImpl gm, Options o, PrintStream err) throws IOException {
        if (o.port == null) {
            return null;
        }
        err.println("goal-manager: the HTTP API is not available in this build");
        return null;
    }

    static void openEditor(GoalManagerImpl gm, Options o, CountDownLatch stop) {
        System.err.println("goal-manager: the editor is not available in this build");
    }
}
