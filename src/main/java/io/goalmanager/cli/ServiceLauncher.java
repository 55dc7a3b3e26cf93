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
