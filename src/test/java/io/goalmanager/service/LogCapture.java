package io.goalmanager.service;

import org.apache.logging.log4j.Level;
import org.apache.logging.log4j.LogManager;
import org.apache.logging.log4j.core.LoggerContext;
import org.apache.logging.log4j.core.appender.WriterAppender;
import org.apache.logging.log4j.core.config.Configuration;
import org.apache.logging.log4j.core.config.LoggerConfig;
import org.apache.logging.log4j.core.layout.PatternLayout;

import java.io.StringWriter;

/**
 * Catches the lines of one logger while a test provokes them, so that the test can assert them and a
 * green run does not print them.
 */
final class LogCapture implements AutoCloseable {
    private final LoggerContext context = (LoggerContext) LogManager.getContext(false);
    private final StringWriter lines = new StringWriter();
    private final WriterAppender appender;
    private final String name;

    LogCapture(Class<?> logger) {
        this.name = logger.getName();
        appender = WriterAppender.newBuilder().setName("capture-" + name).setTarget(lines)
                .setLayout(PatternLayout.newBuilder().withPattern("%-5level %msg%n").build()).build();
        appender.start();
        Configuration c = context.getConfiguration();
        LoggerConfig own = new LoggerConfig(name, Level.ALL, false); // not additive: nothing reaches the console
        own.addAppender(appender, null, null);
        c.addLogger(name, own);
        context.updateLoggers();
    }

    /** What was logged so far. */
    String text() {
        return lines.toString();
    }

    @Override
    public void close() {
        context.getConfiguration().removeLogger(name);
        context.updateLoggers();
        appender.stop();
    }
}
