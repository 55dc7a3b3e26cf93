package io.goalmanager.testsupport;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.util.List;

/**
 * Takes over {@code System.out} while a test runs code that prints on purpose (an example of the
 * docs, the demo robot), so that the test asserts the lines instead of the console showing them.
 * Close it to give {@code System.out} back.
 */
public final class StdoutCapture implements AutoCloseable {
    private final PrintStream previous = System.out;
    private final ByteArrayOutputStream bytes = new ByteArrayOutputStream();

    public StdoutCapture() {
        System.setOut(new PrintStream(bytes, true, StandardCharsets.UTF_8));
    }

    /** The lines printed so far. */
    public List<String> lines() {
        String text = bytes.toString(StandardCharsets.UTF_8);
        return text.isEmpty() ? List.of() : List.of(text.split("\\R"));
    }

    @Override
    public void close() {
        System.out.flush();
        System.setOut(previous);
    }
}
