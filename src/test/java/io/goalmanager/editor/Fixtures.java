package io.goalmanager.editor;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.asl.AslLoader;
import io.goalmanager.asl.AslWriter;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

/** The robot scripts of the editor tests, copied into a folder, and a Goal Manager on them. */
final class Fixtures {
    static final List<String> ROBOT_FILES = List.of("navigation.asl", "manipulation.asl", "tasks/tidy.asl");

    private Fixtures() {
    }

    /** Copies the robot scripts into {@code dir/robot}; returns that folder. */
    static Path robotScripts(Path dir) {
        Path root = dir.resolve("robot");
        try {
            for (String f : ROBOT_FILES) {
                Path to = root.resolve(f);
                Files.createDirectories(to.getParent());
                try (InputStream in = Fixtures.class.getResourceAsStream("/editor/robot/" + f)) {
                    Files.copy(in, to);
                }
            }
            Files.writeString(dir.resolve("flat.pl"), "at(self,hallway).\nlocated(mug,kitchen).\nlocated(book,kitchen).\n");
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return root;
    }

    /** A Goal Manager with the robot scripts of {@code dir/robot}, the flat's facts and the test arm. */
    static GoalManagerImpl robot(Path dir) {
        Path root = robotScripts(dir);
        return GoalManagerImpl.builder().dbFile(root).beliefInit(dir.resolve("flat.pl")).component(new TestArm()).build();
    }

    /** True once AslWriter is implemented (another branch); tests of what it writes wait for it. */
    static boolean writerAvailable() {
        try {
            AslWriter.write(new AslLoader().load("() = a() {\n}\n", "a").definitions().get(0));
            return true;
        } catch (UnsupportedOperationException e) {
            return false;
        }
    }
}
