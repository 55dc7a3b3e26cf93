package io.goalmanager.asl;

import io.goalmanager.asl.ast.ActionDefinition;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Collectors;
import java.util.stream.Stream;

import static org.assertj.core.api.Assertions.assertThat;

/** Loading helpers and the script folders the ASL tests use. */
final class AslTestSupport {
    /** The shared conformance cases (outside the repository, next to the worktree). */
    static final Path CONFORMANCE = Path.of("..", "shared", "conformance", "cases");
    /** The project's own ASL test scripts. */
    static final Path RESOURCES = Path.of("src", "test", "resources", "asl");
    /** ASL scripts that ship with the project, when there are any. */
    static final Path SCRIPTS = Path.of("scripts");
    /** The conformance case that must not load. */
    static final String SYNTAX_ERROR_CASE = "c29-syntax-error.asl";

    private AslTestSupport() {
    }

    static LoadResult load(String text) {
        return new AslLoader().load(text, "test.asl");
    }

    /** Loads text that must have no error and returns its definitions. */
    static List<ActionDefinition> loadOk(String text) {
        LoadResult r = load(text);
        assertThat(r.errors()).as("errors of\n%s", text).isEmpty();
        return r.definitions();
    }

    /** Loads text holding exactly one action. */
    static ActionDefinition single(String text) {
        List<ActionDefinition> defs = loadOk(text);
        assertThat(defs).hasSize(1);
        return defs.get(0);
    }

    /** The body statements of a one-action script whose body is {@code body}. */
    static List<io.goalmanager.asl.ast.Stmt> body(String body) {
        return single("() = test() {\n" + body + "\n}\n").body().statements();
    }

    /** The .asl files under {@code dir} (recursively, sorted); empty when the folder is missing. */
    static List<Path> aslFiles(Path dir) {
        if (!Files.isDirectory(dir)) {
            return List.of();
        }
        try (Stream<Path> s = Files.walk(dir)) {
            return s.filter(p -> p.toString().endsWith(".asl")).sorted().collect(Collectors.toList());
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** Every conformance case that is meant to load. */
    static List<Path> loadableConformanceCases() {
        return aslFiles(CONFORMANCE).stream()
                .filter(p -> !p.getFileName().toString().equals(SYNTAX_ERROR_CASE))
                .collect(Collectors.toList());
    }

    static String read(Path p) {
        try {
            return Files.readString(p);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
