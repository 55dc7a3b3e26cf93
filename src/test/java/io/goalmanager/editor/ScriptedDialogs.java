package io.goalmanager.editor;

import java.awt.Component;
import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.List;

/** Dialog answers given in advance by a test; every question asked is recorded. */
final class ScriptedDialogs implements EditorDialogs {
    final Deque<Object> answers = new ArrayDeque<>();
    final List<String> asked = new ArrayList<>();
    final List<String> errors = new ArrayList<>();

    ScriptedDialogs answer(Object a) {
        answers.add(a);
        return this;
    }

    private Object next(String question) {
        asked.add(question);
        if (answers.isEmpty()) {
            throw new AssertionError("unexpected dialog: " + question);
        }
        return answers.poll();
    }

    @Override
    public Path saveFile(Component parent, String title, Path suggestion) {
        return (Path) next(title);
    }

    @Override
    public Path openFile(Component parent, String title, Path start, boolean folder) {
        return (Path) next(title);
    }

    @Override
    public int choose(Component parent, String title, String message, String... options) {
        return (Integer) next(title + ": " + message);
    }

    @Override
    public String input(Component parent, String title, String message, String initial) {
        Object a = next(title + ": " + message);
        return a == null ? initial : (String) a;
    }

    @Override
    public void error(Component parent, String title, String message) {
        errors.add(title + ": " + message);
    }
}
