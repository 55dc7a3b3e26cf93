package io.goalmanager.testsupport;

import org.apache.logging.log4j.Level;
import org.apache.logging.log4j.LogManager;
import org.apache.logging.log4j.core.LogEvent;
import org.apache.logging.log4j.core.LoggerContext;
import org.apache.logging.log4j.core.appender.AbstractAppender;
import org.apache.logging.log4j.core.config.Configuration;
import org.apache.logging.log4j.core.config.LoggerConfig;
import org.apache.logging.log4j.core.config.Property;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.stream.Collectors;

/**
 * Takes over one logger (and the loggers below it) while a test provokes the failures it logs: its
 * lines are kept, to be asserted, instead of printed, so that a green run shows only what needs a
 * reader. Lines of every other logger still reach the console. The logger keeps the level it had,
 * so the test sees exactly what a user would; close the capture to give the logger back.
 *
 * <pre>{@code
 * try (LogCapture log = LogCapture.of(GoalExecutor.class)) {
 *     ... provoke ...
 *     assertThat(log.messages()).containsExactly("ERROR task failed on gx-throw-1");
 * }
 * }</pre>
 */
public final class LogCapture implements AutoCloseable {
    private final LoggerContext context = (LoggerContext) LogManager.getContext(false);
    private final String name;
    private final LoggerConfig previous;
    private final AbstractAppender appender;
    private final List<LogEvent> events = new CopyOnWriteArrayList<>();

    private LogCapture(String name, Level level) {
        this.name = name;
        Configuration c = context.getConfiguration();
        LoggerConfig exact = c.getLoggers().get(name);
        this.previous = exact;
        Level keep = level != null ? level : c.getLoggerConfig(name).getLevel();
        appender = new AbstractAppender("capture-" + name, null, null, true, Property.EMPTY_ARRAY) {
            @Override
            public void append(LogEvent event) {
                events.add(event.toImmutable());
            }
        };
        appender.start();
        LoggerConfig own = new LoggerConfig(name, keep, false); // not additive: nothing reaches the console
        own.addAppender(appender, null, null);
        if (exact != null) {
            c.removeLogger(name);
        }
        c.addLogger(name, own);
        context.updateLoggers();
    }

    /** Captures the logger of this class (and those below it), at its configured level. */
    public static LogCapture of(Class<?> loggerOf) {
        return new LogCapture(loggerOf.getName(), null);
    }

    /** Captures the logger of this name (and those below it), at its configured level. */
    public static LogCapture of(String name) {
        return new LogCapture(name, null);
    }

    /** Captures the logger of this name at {@code level}, for a test of what is logged below the configured level. */
    public static LogCapture of(String name, Level level) {
        return new LogCapture(name, level);
    }

    /** Every line so far, {@code LEVEL message}. */
    public List<String> messages() {
        return events.stream().map(e -> e.getLevel() + " " + e.getMessage().getFormattedMessage())
                .collect(Collectors.toCollection(ArrayList::new));
    }

    /**
     * Waits until at least {@code n} lines have been logged (by any thread) or {@code ms} pass, then
     * returns every line so far: for failures logged after the test can see their effect.
     */
    public List<String> awaitMessages(int n, long ms) throws InterruptedException {
        long deadline = System.nanoTime() + ms * 1_000_000L;
        while (events.size() < n && System.nanoTime() < deadline) {
            Thread.sleep(5);
        }
        return messages();
    }

    /** Every line so far, {@code LEVEL message} with the level padded to five characters, one per line. */
    public String text() {
        StringBuilder b = new StringBuilder();
        for (LogEvent e : events) {
            b.append(String.format("%-5s %s%n", e.getLevel(), e.getMessage().getFormattedMessage()));
        }
        return b.toString();
    }

    /** Every event so far (immutable copies), for a test that needs more than the message: its context data. */
    public List<LogEvent> events() {
        return new ArrayList<>(events);
    }

    /** The exceptions logged with the lines so far, in order. */
    public List<Throwable> thrown() {
        return events.stream().map(LogEvent::getThrown).filter(t -> t != null)
                .collect(Collectors.toCollection(ArrayList::new));
    }

    @Override
    public void close() {
        Configuration c = context.getConfiguration();
        c.removeLogger(name);
        if (previous != null) {
            c.addLogger(name, previous);
        }
        context.updateLoggers();
        appender.stop();
    }
}
