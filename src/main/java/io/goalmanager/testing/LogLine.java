package io.goalmanager.testing;

/**
 * One {@code op:log} call of a script.
 *
 * @param goalId  the goal whose script logged (its async blocks log under the same id)
 * @param level   the level in capitals: {@code TRACE DEBUG INFO WARN ERROR}
 * @param message the text, with the script's variables already replaced
 */
public record LogLine(long goalId, String level, String message) {
    @Override
    public String toString() {
        return level + " " + message;
    }
}
