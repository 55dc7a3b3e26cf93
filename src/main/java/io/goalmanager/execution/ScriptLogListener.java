package io.goalmanager.execution;

/** Told of every {@code op:log} line of every goal (tests, the editor, the service). Must be quick. */
@FunctionalInterface
public interface ScriptLogListener {
    /**
     * @param goalId  the goal whose script logged
     * @param level   the level name in capitals ({@code INFO})
     * @param message the message text
     */
    void logged(long goalId, String level, String message);
}
