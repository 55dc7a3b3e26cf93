package io.goalmanager.testsupport;

import org.apache.logging.log4j.Level;
import org.apache.logging.log4j.LogManager;
import org.apache.logging.log4j.core.LogEvent;
import org.apache.logging.log4j.core.Logger;
import org.apache.logging.log4j.core.appender.AbstractAppender;
import org.apache.logging.log4j.core.config.Property;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;

/**
 * Takes over one logger for a test: its lines are kept (to be asserted) instead of printed, so that
 * a provoked failure does not show in a green run. Close it to restore the logger.
 */
public final class LogCapture implements AutoCloseable {
    private final Logger logger;
    private final AbstractAppender appender;
    private final boolean additive;
    private final Level level;
    private final List<String> messages = new CopyOnWriteArrayList<>();

    private LogCapture(Logger logger) {
        this.logger = logger;
        this.additive = logger.isAdditive();
        this.level = logger.getLevel();
        this.appender = new AbstractAppender("capture-" + logger.getName(), null, null, true, Property.EMPTY_ARRAY) {
            @Override
            public void append(LogEvent event) {
                messages.add(event.getLevel() + " " + event.getMessage().getFormattedMessage());
            }
        };
        appender.start();
        logger.addAppender(appender);
        logger.setAdditive(false);
    }

    public static LogCapture of(Class<?> loggerOf) {
        return new LogCapture((Logger) LogManager.getLogger(loggerOf));
    }

    public static LogCapture of(String name) {
        return new LogCapture((Logger) LogManager.getLogger(name));
    }

    /** Every line so far, {@code LEVEL message}. */
    public List<String> messages() {
        return new ArrayList<>(messages);
    }

    @Override
    public void close() {
        logger.removeAppender(appender);
        logger.setAdditive(additive);
        logger.setLevel(level);
        appender.stop();
    }
}
