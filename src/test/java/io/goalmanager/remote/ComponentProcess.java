package io.goalmanager.remote;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;

/**
 * A second JVM on this machine running {@link RemoteComponent#main} with the test class path,
 * attached to a Goal Manager of the test. Its stdout and stderr go to files (pipes would be lost
 * when the process is killed), which the test reads.
 */
public final class ComponentProcess implements AutoCloseable {
    private final Process process;
    private final Path out;
    private final Path err;

    private ComponentProcess(Process process, Path out, Path err) {
        this.process = process;
        this.out = out;
        this.err = err;
    }

    /** Starts {@code RemoteComponent HOST:PORT CLASS ARGS...}; output files go to {@code dir}. */
    public static ComponentProcess start(Path dir, String target, String componentClass, String... args) throws IOException {
        Files.createDirectories(dir);
        Path out = Files.createTempFile(dir, "component-", ".out");
        Path err = Files.createTempFile(dir, "component-", ".err");
        List<String> cmd = new ArrayList<>(List.of(java(), "-XX:+UseSerialGC", "-XX:TieredStopAtLevel=1", "-Xshare:auto",
                "-cp", System.getProperty("java.class.path"), RemoteComponent.class.getName()));
        cmd.addAll(List.of(args));
        cmd.add(target);
        cmd.add(componentClass);
        Process p = new ProcessBuilder(cmd).redirectOutput(out.toFile()).redirectError(err.toFile()).start();
        return new ComponentProcess(p, out, err);
    }

    static String java() {
        return Path.of(System.getProperty("java.home"), "bin", "java").toString();
    }

    /** Waits until stderr says the component attached for the {@code n}-th time. */
    public void awaitAttached(int n, long millis) throws InterruptedException {
        awaitCount(err, "remote-component: attached ", n, millis);
    }

    /** Waits until stdout holds {@code n} lines containing {@code text}. */
    public void awaitOutput(String text, int n, long millis) throws InterruptedException {
        awaitCount(out, text, n, millis);
    }

    /** The lines of stdout so far. */
    public List<String> output() {
        return lines(out);
    }

    public String errors() {
        return String.join("\n", lines(err));
    }

    private void awaitCount(Path file, String text, int n, long millis) throws InterruptedException {
        long deadline = System.currentTimeMillis() + millis;
        while (System.currentTimeMillis() < deadline) {
            if (lines(file).stream().filter(l -> l.contains(text)).count() >= n) {
                return;
            }
            if (!process.isAlive()) {
                throw new AssertionError("the component process ended (" + process.exitValue() + "): " + errors());
            }
            Thread.sleep(10);
        }
        throw new AssertionError("no " + n + " lines '" + text + "' within " + millis + " ms; stdout "
                + lines(out) + ", stderr " + errors());
    }

    private static List<String> lines(Path file) {
        try {
            return Files.readAllLines(file, StandardCharsets.UTF_8);
        } catch (IOException e) {
            return List.of();
        }
    }

    /** Kills it as a crash would (SIGKILL: no detach, no clean-up). */
    public void kill() throws InterruptedException {
        process.destroyForcibly();
        process.waitFor(10, TimeUnit.SECONDS);
    }

    public Process process() {
        return process;
    }

    @Override
    public void close() throws InterruptedException {
        process.destroy();
        if (!process.waitFor(10, TimeUnit.SECONDS)) {
            process.destroyForcibly();
            process.waitFor(10, TimeUnit.SECONDS);
        }
    }
}
