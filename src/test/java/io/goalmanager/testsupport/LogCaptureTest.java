package io.goalmanager.testsupport;

import org.apache.logging.log4j.Level;
import org.apache.logging.log4j.LogManager;
import org.apache.logging.log4j.Logger;
import org.apache.logging.log4j.core.LoggerContext;
import org.apache.logging.log4j.core.appender.ConsoleAppender;
import org.apache.logging.log4j.core.config.Configuration;
import org.apache.logging.log4j.core.config.LoggerConfig;
import org.junit.jupiter.api.Test;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * The convention of a quiet test run: what a test provokes on purpose it captures and asserts;
 * everything else at WARN or above still reaches the console.
 */
class LogCaptureTest {
    private static final String NAME = "io.goalmanager.testsupport.LogCaptureTest.provoked";

    private static Configuration config() {
        return ((LoggerContext) LogManager.getContext(false)).getConfiguration();
    }

    @Test
    void unexpectedWarningsStillReachTheConsole() {
        LoggerConfig root = config().getRootLogger();
        assertThat(root.getLevel()).isEqualTo(Level.WARN);
        assertThat(root.getAppenders().values()).anyMatch(a -> a instanceof ConsoleAppender);
        LoggerConfig own = config().getLoggerConfig("io.goalmanager.goal.BasicGoalManager");
        assertThat(own.getName()).as("no logger of the Goal Manager is silenced for tests").isEmpty();
    }

    @Test
    void aCaptureKeepsTheLinesAtTheConfiguredLevelAndGivesTheLoggerBack() {
        Logger logger = LogManager.getLogger(NAME);
        try (LogCapture log = LogCapture.of(NAME)) {
            logger.info("not at the configured level");
            logger.warn("provoked {}", 1, new IllegalStateException("on purpose"));
            logger.error("provoked 2");
            assertThat(log.messages()).containsExactly("WARN provoked 1", "ERROR provoked 2");
            assertThat(log.text()).isEqualTo("WARN  provoked 1%nERROR provoked 2%n".formatted());
            assertThat(log.thrown()).extracting(Throwable::getMessage).containsExactly("on purpose");
            assertThat(config().getLoggerConfig(NAME).isAdditive()).as("kept off the console").isFalse();
        }
        assertThat(config().getLoggerConfig(NAME).getName()).as("given back to the root").isEmpty();
    }

    @Test
    void aCaptureOfAConfiguredLoggerRestoresItsConfiguration() {
        LoggerConfig before = config().getLoggerConfig("belief");
        assertThat(before.getName()).isEqualTo("belief");
        try (LogCapture log = LogCapture.of("belief")) {
            LogManager.getLogger("belief").info("a change");
            assertThat(log.messages()).containsExactly("INFO a change");
        }
        assertThat(config().getLoggerConfig("belief")).isSameAs(before);
    }

    @Test
    void aCaptureMayLowerTheLevel() {
        try (LogCapture log = LogCapture.of(NAME, Level.DEBUG)) {
            LogManager.getLogger(NAME).debug("traced");
            assertThat(log.messages()).containsExactly("DEBUG traced");
        }
        assertThat(LogManager.getLogger(NAME).isDebugEnabled()).isFalse();
    }
}
