package io.goalmanager.editor;

import io.goalmanager.asl.LoadResult;
import io.goalmanager.asl.ast.Pos;
import io.goalmanager.db.ActionEntry;
import io.goalmanager.db.PrimitiveEntry;
import io.goalmanager.db.ScriptEntry;

import java.awt.Component;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import java.util.function.Consumer;

/**
 * The editor's commands on scripts and the Action Database, as the menus, context menus and
 * double-clicks call them: they use the {@link EditorWorkspace} for the work, the script tabs to
 * show text, the dialogs to ask, and the status line to say what happened.
 *
 * <p>A command on the Action Database that changes a script file (duplicate, delete, new action
 * in a file) takes effect at once when the file has no other unsaved changes: the change is made
 * in the file's tab (so Undo takes it back), saved and loaded. When the tab holds other unsaved
 * changes, the change is made there and left for the user to save.
 */
final class ScriptCommands {
    private final EditorWorkspace ws;
    private final ScriptEditorPanel editor;
    private final EditorDialogs dialogs;
    private final Component parent;
    private final Consumer<String> status;
    private final Runnable filesChanged;

    /**
     * @param status       shows a line of what happened
     * @param filesChanged told when files were created, so the script tree scans again
     */
    ScriptCommands(EditorWorkspace ws, ScriptEditorPanel editor, EditorDialogs dialogs, Component parent,
                   Consumer<String> status, Runnable filesChanged) {
        this.ws = ws;
        this.editor = editor;
        this.dialogs = dialogs;
        this.parent = parent;
        this.status = status;
        this.filesChanged = filesChanged;
    }

    EditorWorkspace workspace() {
        return ws;
    }

    // ------------------------------------------------------------------ files

    /**
     * Opens a file in a tab (or selects its tab) and, when {@code load} and it is not loaded yet,
     * loads it into the Action Database.
     */
    ScriptTab openFile(Path file, boolean load) {
        ScriptTab t = editor.findFile(file);
        if (t == null) {
            String text;
            try {
                text = EditorWorkspace.read(file);
            } catch (RuntimeException e) {
                dialogs.error(parent, "Open", "Cannot read " + file + ": " + e.getMessage());
                return null;
            }
            t = new ScriptTab(ScriptTab.Kind.FILE, file, ws.sourceOf(file), file.getFileName().toString(), text,
                    ws.checks());
            editor.add(t);
            t.checkNow();
        } else {
            editor.select(t);
        }
        if (load && !ws.isLoaded(file)) {
            report(file.getFileName().toString(), ws.loadFile(file));
        } else {
            status.accept("Opened " + EditorWindow.shortPath(file));
        }
        return t;
    }

    /** Loads a file from disk into the Action Database (replacing its entries). */
    LoadResult loadFile(Path file) {
        LoadResult r = ws.loadFile(file);
        report(file.getFileName().toString(), r);
        return r;
    }

    /** Loads every script file under a folder. */
    void loadAll(List<Path> files) {
        int ok = 0;
        int failed = 0;
        for (Path f : files) {
            if (ws.loadFile(f).ok()) {
                ok++;
            } else {
                failed++;
            }
        }
        status.accept("Loaded " + ok + " file" + (ok == 1 ? "" : "s") + (failed > 0 ? "; " + failed
                + " with errors not loaded (open them to see the problems)" : ""));
    }

    /** Removes a file's entries from the Action Database (the file stays as it is). */
    void unloadFile(Path file) {
        int n = ws.unload(ws.sourceOf(file));
        status.accept("Removed " + n + " action" + (n == 1 ? "" : "s") + " of " + file.getFileName()
                + " from the Action Database");
    }

    /** Asks for a new script file's name in a folder, creates it and opens it. */
    void newFile(Path folder) {
        String name = dialogs.input(parent, "New script file", "Name of the new file in " + folder + ":", "actions.asl");
        if (name == null || name.isBlank()) {
            return;
        }
        Path file = folder.resolve(name.endsWith(".asl") ? name : name + ".asl");
        guard("New script file", () -> {
            if (!ws.createFile(file)) {
                dialogs.error(parent, "New script file", file + " exists already");
                return;
            }
            filesChanged.run();
            openFile(file, false);
            status.accept("Created " + EditorWindow.shortPath(file));
        });
    }

    /** Asks for a folder of scripts to show in the script tree. */
    void addFolder() {
        Path dir = dialogs.openFile(parent, "Add a script folder", ws.roots().isEmpty() ? null : ws.roots().get(0), true);
        if (dir != null && ws.addRoot(dir)) {
            filesChanged.run();
        }
    }

    // ------------------------------------------------------------------ entries

    /**
     * Opens an entry's definition: its file at its line, or (for an action without a file) its
     * text written by AslWriter in a new tab; a primitive's in a read-only tab.
     */
    void openEntry(ActionEntry e) {
        guard("Open action", () -> {
            Optional<Path> file = ws.fileOf(e);
            if (file.isPresent()) {
                ScriptTab t = openFile(file.get(), false);
                Pos p = ((ScriptEntry) e).getDefinition().pos();
                if (t != null && p.line() > 0) {
                    t.goTo(p.line(), p.column());
                }
                status.accept(e.getName() + " in " + EditorWindow.shortPath(file.get()) + (p.line() > 0 ? " at line " + p.line() : ""));
                return;
            }
            if (e instanceof PrimitiveEntry) {
                String title = e.getName() + " (primitive)";
                ScriptTab t = editor.findTitled(title);
                if (t == null) {
                    t = new ScriptTab(ScriptTab.Kind.READ_ONLY, null, e.getSource(), title,
                            EditorWorkspace.definitionText(e), null);
                    editor.add(t);
                } else {
                    editor.select(t);
                }
                status.accept(e.getName() + " is a Java method of " + e.getSource() + " (read only)");
                return;
            }
            // a script loaded from text without a file: its tab if it is open, else its text
            for (ScriptTab t : editor.tabs()) {
                if (t.source().equals(e.getSource()) && t.kind() != ScriptTab.Kind.READ_ONLY) {
                    editor.select(t);
                    Pos p = ((ScriptEntry) e).getDefinition().pos();
                    if (p.line() > 0) {
                        t.goTo(p.line(), p.column());
                    }
                    return;
                }
            }
            ScriptTab t = new ScriptTab(ScriptTab.Kind.UNTITLED, null, ws.newUntitledSource(), e.getName(),
                    EditorWorkspace.definitionText(e), ws.checks());
            t.replaces(e);
            editor.add(t);
            t.checkNow();
            status.accept(e.getName() + " comes from " + e.getSource() + " (no file): Save As writes it to one");
        });
    }

    /** Removes entries from the Action Database; their files do not change. */
    void removeEntries(List<ActionEntry> entries) {
        int n = 0;
        for (ActionEntry e : entries) {
            if (ws.removeEntry(e)) {
                n++;
            }
        }
        status.accept("Removed " + n + " action" + (n == 1 ? "" : "s") + " from the Action Database (files unchanged)");
    }

    /** Duplicates a script entry under a fresh name, right after it in its file (or in a new tab). */
    void duplicate(ActionEntry e) {
        if (!(e instanceof ScriptEntry)) {
            dialogs.error(parent, "Duplicate", e.getName() + " is a Java primitive: there is no ASL to duplicate");
            return;
        }
        ScriptEntry s = (ScriptEntry) e;
        String name = ws.copyName(e.getName());
        guard("Duplicate", () -> {
            Optional<Path> file = ws.fileOf(e);
            if (file.isPresent()) {
                ScriptTab t = openFile(file.get(), false);
                if (t != null) {
                    changeFile(t, EditorWorkspace.duplicate(s, name, t.text()), "Duplicated " + e.getName() + " as " + name);
                }
                return;
            }
            ScriptText.Edit copy = EditorWorkspace.duplicate(s, name, null);
            ScriptTab t = new ScriptTab(ScriptTab.Kind.UNTITLED, null, ws.newUntitledSource(), name, copy.text(),
                    ws.checks());
            editor.add(t);
            LoadResult r = ws.loadText(t.text(), t.source());
            report(t.title(), r);
        });
    }

    /** Deletes a script entry's definition from its file (after asking). */
    void deleteFromFile(ActionEntry e) {
        Optional<Path> file = ws.fileOf(e);
        if (file.isEmpty()) {
            dialogs.error(parent, "Delete", e.getName() + " is not in a script file; Remove takes it out of the Action Database");
            return;
        }
        if (dialogs.choose(parent, "Delete", "Delete the definition of " + e.getName() + " from "
                + file.get().getFileName() + "?", "Delete", "Cancel") != 0) {
            return;
        }
        guard("Delete", () -> {
            ScriptTab t = openFile(file.get(), false);
            if (t != null) {
                changeFile(t, EditorWorkspace.deleteDefinition((ScriptEntry) e, t.text()), "Deleted " + e.getName());
            }
        });
    }

    /** Starts a new action from the template: at the end of {@code file}, or in a new tab when null. */
    void newAction(Path file) {
        String name = dialogs.input(parent, "New action", "Name of the new action:", ws.newActionName());
        if (name == null) {
            return;
        }
        name = name.strip();
        if (!name.matches("[a-zA-Z_$][a-zA-Z0-9_$]*")) {
            dialogs.error(parent, "New action", "'" + name + "' is not a name (letters, digits, _ and $, not starting with a digit)");
            return;
        }
        String text = EditorWorkspace.template(name);
        if (file != null) {
            String n = name;
            guard("New action", () -> {
                ScriptTab t = openFile(file, false);
                if (t != null) {
                    changeFile(t, ScriptText.append(t.text(), text), "Added " + n);
                }
            });
            return;
        }
        ScriptTab t = new ScriptTab(ScriptTab.Kind.UNTITLED, null, ws.newUntitledSource(), name, text, ws.checks());
        editor.add(t);
        t.goTo(2, 1);
        t.checkNow();
        status.accept("New action " + name + ": F5 loads it into the Action Database, Ctrl+S saves it to a file");
    }

    /** Writes the definitions of entries to a new file (through AslWriter) and opens it. */
    void export(List<ActionEntry> entries) {
        if (entries.isEmpty()) {
            return;
        }
        Path dir = ws.roots().stream().filter(Files::isDirectory).findFirst().orElse(Path.of("."));
        String base = entries.size() == 1 ? entries.get(0).getName() : "exported";
        Path file = dialogs.saveFile(parent, "Export " + entries.size() + " action" + (entries.size() == 1 ? "" : "s"),
                dir.resolve(base + ".asl"));
        if (file == null) {
            return;
        }
        if (Files.exists(file) && dialogs.choose(parent, "Export", file + " exists. Replace it?", "Replace", "Cancel") != 0) {
            return;
        }
        guard("Export", () -> {
            EditorWorkspace.ExportResult r = ws.export(entries, file);
            filesChanged.run();
            ScriptTab t = editor.findFile(file);
            if (t != null) {
                t.setText(EditorWorkspace.read(file));
            } else {
                openFile(file, false);
            }
            status.accept("Exported " + r.written() + " action" + (r.written() == 1 ? "" : "s") + " to " + EditorWindow.shortPath(file)
                    + (r.skipped().isEmpty() ? "" : " (" + r.skipped().size() + " primitive"
                    + (r.skipped().size() == 1 ? "" : "s") + " left out: they are Java methods)"));
        });
    }

    // ------------------------------------------------------------------ tabs

    /** Saves a tab: a file as written, a tab without a file through Save As. */
    boolean save(ScriptTab t) {
        if (t == null || t.kind() == ScriptTab.Kind.READ_ONLY) {
            return false;
        }
        if (t.kind() == ScriptTab.Kind.UNTITLED) {
            return saveAs(t);
        }
        boolean[] ok = {false};
        guard("Save", () -> {
            EditorWorkspace.SaveResult r = ws.saveFile(t.file(), t.textForFile());
            t.saved(t.file(), ws.sourceOf(t.file()), t.title());
            t.checkNow();
            report("Saved " + t.title(), r.load());
            ok[0] = true;
        });
        return ok[0];
    }

    /**
     * Saves a tab to a file the user chooses. A tab without a file saves its definitions through
     * AslWriter (appended to the file, or replacing it); a file's tab writes its text to the new file.
     */
    boolean saveAs(ScriptTab t) {
        if (t == null || t.kind() == ScriptTab.Kind.READ_ONLY) {
            return false;
        }
        Path dir = ws.roots().stream().filter(Files::isDirectory).findFirst().orElse(Path.of("."));
        Path file = dialogs.saveFile(parent, "Save " + t.title() + " as",
                t.file() != null ? t.file() : dir.resolve(t.title() + ".asl"));
        if (file == null) {
            return false;
        }
        boolean append = false;
        if (Files.exists(file) && (t.file() == null || !file.toAbsolutePath().normalize()
                .equals(t.file().toAbsolutePath().normalize()))) {
            if (t.kind() == ScriptTab.Kind.UNTITLED) {
                int c = dialogs.choose(parent, "Save as", file + " exists.", "Add to its end", "Replace it", "Cancel");
                if (c != 0 && c != 1) {
                    return false;
                }
                append = c == 0;
            } else if (dialogs.choose(parent, "Save as", file + " exists. Replace it?", "Replace it", "Cancel") != 0) {
                return false;
            }
        }
        boolean[] ok = {false};
        boolean add = append;
        guard("Save as", () -> {
            EditorWorkspace.SaveResult r;
            if (t.kind() == ScriptTab.Kind.UNTITLED) {
                r = ws.saveDefinitions(t.text(), t.source(), file, add);
                if (!r.written()) {
                    t.checkNow();
                    dialogs.error(parent, "Save as", t.title() + " has " + r.load().errors().size()
                            + " error(s) and was not saved:\n" + r.load().errors().get(0));
                    return;
                }
                if (t.replaced() != null) {
                    ws.removeEntry(t.replaced());
                }
                t.setText(EditorWorkspace.read(file));
            } else {
                r = ws.saveFile(file, t.textForFile());
            }
            t.saved(file, ws.sourceOf(file), file.getFileName().toString());
            t.checkNow();
            filesChanged.run();
            report("Saved " + file.getFileName(), r.load());
            ok[0] = true;
        });
        return ok[0];
    }

    /** Loads the tab's text as it is (saved or not) into the Action Database under the tab's source. */
    void loadBuffer(ScriptTab t) {
        if (t == null || t.kind() == ScriptTab.Kind.READ_ONLY) {
            return;
        }
        LoadResult r = ws.loadText(t.text(), t.source());
        if (r.ok() && t.replaced() != null) {
            ws.removeEntry(t.replaced());
        }
        t.checkNow();
        report(t.title() + (t.isDirty() ? " (unsaved text)" : ""), r);
    }

    /** Closes a tab, asking first when it has unsaved changes; false when the user keeps it. */
    boolean close(ScriptTab t) {
        if (t == null) {
            return true;
        }
        if (t.isDirty()) {
            editor.select(t);
            int c = dialogs.choose(parent, "Close " + t.title(), t.title() + " has unsaved changes.", "Save", "Discard",
                    "Cancel");
            if (c == 0 && !save(t)) {
                return false;
            }
            if (c != 0 && c != 1) {
                return false;
            }
        }
        editor.remove(t);
        return true;
    }

    /** Asks about every tab with unsaved changes; false when the user wants to stay. */
    boolean closeAll() {
        for (ScriptTab t : editor.tabs()) {
            if (t.isDirty() && !close(t)) {
                return false;
            }
        }
        return true;
    }

    // ------------------------------------------------------------------ helpers

    /** Makes an edit in a file's tab; saves and loads it unless the tab had other unsaved changes. */
    private void changeFile(ScriptTab t, ScriptText.Edit edit, String what) {
        boolean hadChanges = t.isDirty();
        t.edit(edit.text(), edit.offset());
        if (hadChanges) {
            status.accept(what + " in " + t.title() + ", which has other unsaved changes: save it (Ctrl+S) to load it");
            return;
        }
        EditorWorkspace.SaveResult r = ws.saveFile(t.file(), t.textForFile());
        t.saved(t.file(), ws.sourceOf(t.file()), t.title());
        t.checkNow();
        report(what + " in " + t.title() + " (Undo takes it back)", r.load());
    }

    private void report(String what, LoadResult r) {
        if (r == null) {
            status.accept(what);
        } else if (r.ok()) {
            int n = r.definitions().size();
            status.accept(what + ": " + n + " action" + (n == 1 ? "" : "s") + " loaded into the Action Database"
                    + (r.warnings().isEmpty() ? "" : ", " + r.warnings().size() + " warning"
                    + (r.warnings().size() == 1 ? "" : "s")));
        } else {
            int n = r.errors().size();
            status.accept(what + ": not loaded, " + n + " error" + (n == 1 ? "" : "s") + " (first: " + r.errors().get(0)
                    + "); the Action Database keeps its earlier entries");
        }
    }

    /** Runs a command; a failure becomes an error dialog instead of an exception on the event thread. */
    private void guard(String title, Runnable r) {
        try {
            r.run();
        } catch (RuntimeException e) {
            String m = e.getMessage() == null ? e.toString() : e.getMessage();
            status.accept(title + " failed: " + m);
            dialogs.error(parent, title, m);
        }
    }
}
