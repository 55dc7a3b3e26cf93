package io.goalmanager.db;

/**
 * What an operator may ask of the step that calls it: sleeping (so that cancels, timeouts and
 * overall conditions can interrupt it), logging, and the class loader for user classes.
 */
public interface OperatorContext {
    /** Sleeps, waking early (with the step failing or cancelled) when the goal is interrupted. */
    void sleep(long millis);

    /** Logs a line of the script at the given level (trace, debug, info, warn, error). */
    void log(String level, String message);

    /** Loads classes named by scripts ({@code op:newObject}, {@code op:invokeStaticMethod}). */
    ClassLoader classLoader();

    /** A source of random numbers (per Goal Manager). */
    java.util.Random random();
}
