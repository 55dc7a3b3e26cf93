package io.goalmanager.editor;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.asl.AslProblem;
import io.goalmanager.asl.AslWriter;
import io.goalmanager.asl.LoadResult;
import io.goalmanager.asl.ast.ActionDefinition;
import io.goalmanager.asl.ast.Block;
import io.goalmanager.asl.ast.Pos;
import io.goalmanager.db.ActionEntry;
import io.goalmanager.db.PrimitiveEntry;
import io.goalmanager.db.ScriptEntry;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;

/**
 * What the editor does to scripts and the Action Database, without any Swing: loading and
 * unloading script files, removing entries, the text of a definition, duplicating, exporting,
 * deleting a definition from its file, saving. The window calls these; tests call them directly.
 *
 * <p>Files are loaded under the same source name the {@code -dbfile} loading gave them, so that
 * reloading a file replaces its entries. Definitions are written as text by {@link AslWriter};
 * a file saved from the editor keeps the text as the user wrote it (comments included).
 *
 * <p>Not thread-safe: the window uses it on the event dispatch thread only.
 */
final class EditorWorkspace {
    /** What saving gave: whether the file was written, and the result of loading it. */
    record SaveResult(Path file, boolean written, LoadResult load) {
        boolean loaded() {
            return written && load != null && load.ok();
        }
    }

    /** What an export wrote: how many definitions, and the primitives left out (they have no ASL body). */
    record ExportResult(Path file, int written, List<ActionEntry> skipped) {
    }

    private final GoalManagerImpl gm;
    private final ScriptChecks checks;
    private final Set<Path> roots = new LinkedHashSet<>();
    private final Map<String, LoadResult> lastResults = new HashMap<>();
    private final Set<String> unloaded = new java.util.HashSet<>();
    private int untitled;
    private long resultsVersion;
    private Sources sources;

    EditorWorkspace(GoalManagerImpl gm) {
        this.gm = gm;
        this.checks = new ScriptChecks(gm.getLoader(), name -> gm.getActionDatabase().hasName(name));
        roots.addAll(gm.getScriptRoots());
        for (LoadResult r : gm.getLoadResults()) {
            lastResults.put(r.source(), r);
        }
    }

    GoalManagerImpl goalManager() {
        return gm;
    }

    ScriptChecks checks() {
        return checks;
    }

    // ------------------------------------------------------------------ script roots and sources

    /** The {@code -dbfile} files and folders, then the ones added in the editor. */
    List<Path> roots() {
        return new ArrayList<>(roots);
    }

    /** Adds a folder or file to the script tree; false when it was there. */
    boolean addRoot(Path path) {
        return roots.add(path);
    }

    /**
     * The source name of a file in the Action Database: the name it was loaded under if it was
     * (whatever the spelling of its path), else the path as given.
     */
    String sourceOf(Path file) {
        String s = sources().bySpelling.get(normal(file));
        return s != null ? s : file.toString();
    }

    /**
     * The sources known (load results and database entries) by normalised path, and the sources
     * that have entries; made again only when the database or the load results changed, because
     * the script tree asks for every file it paints.
     */
    private Sources sources() {
        long v = gm.getActionDatabase().getVersion();
        if (sources == null || sources.dbVersion != v || sources.results != resultsVersion) {
            Map<Path, String> by = new HashMap<>();
            Set<String> withEntries = new java.util.HashSet<>();
            for (ActionEntry e : gm.getActionDatabase().getEntries()) {
                withEntries.add(e.getSource());
            }
            Set<String> all = new LinkedHashSet<>(lastResults.keySet());
            all.addAll(withEntries);
            for (String src : all) {
                Path p = pathOf(src);
                if (p != null) {
                    by.putIfAbsent(normal(p), src);
                }
            }
            sources = new Sources(v, resultsVersion, by, withEntries);
        }
        return sources;
    }

    private record Sources(long dbVersion, long results, Map<Path, String> bySpelling, Set<String> withEntries) {
    }

    /** The script file an entry was loaded from, if it is a file that exists. */
    Optional<Path> fileOf(ActionEntry e) {
        if (!(e instanceof ScriptEntry)) {
            return Optional.empty();
        }
        return fileOfSource(e.getSource());
    }

    /** The file a source names, if it is a file that exists. */
    static Optional<Path> fileOfSource(String source) {
        Path p = pathOf(source);
        return p != null && Files.isRegularFile(p) ? Optional.of(p) : Optional.empty();
    }

    /** True when the file's definitions are in the Action Database. */
    boolean isLoaded(Path file) {
        String s = sourceOf(file);
        if (unloaded.contains(s)) {
            return false;
        }
        LoadResult r = lastResults.get(s);
        return (r != null && r.ok()) || sources().withEntries.contains(s);
    }

    /** The result of the last load of a file (by the editor or at start), or null. */
    LoadResult lastResult(Path file) {
        return lastResults.get(sourceOf(file));
    }

    // ------------------------------------------------------------------ loading

    /** Loads a file into the Action Database (replacing its entries); a file with an error changes nothing. */
    LoadResult loadFile(Path file) {
        String source = sourceOf(file);
        String text;
        try {
            text = Files.readString(file, StandardCharsets.UTF_8);
        } catch (IOException e) {
            LoadResult r = new LoadResult(source, List.of(), List.of(new AslProblem(source, 1, 1,
                    AslProblem.Severity.ERROR, "cannot read file: " + e.getMessage())));
            lastResults.put(source, r);
            resultsVersion++;
            return r;
        }
        return loadText(text, source);
    }

    /** Loads text under {@code source} (replacing that source's entries when it has no error). */
    LoadResult loadText(String text, String source) {
        LoadResult r = gm.loadScriptText(text, source);
        lastResults.put(source, r);
        resultsVersion++;
        if (r.ok()) {
            unloaded.remove(source);
        }
        return r;
    }

    /** Removes every entry of a source from the Action Database; returns how many went. */
    int unload(String source) {
        unloaded.add(source);
        return gm.getActionDatabase().removeSource(source).size();
    }

    /** Removes one entry from the Action Database (its file is not changed). */
    boolean removeEntry(ActionEntry e) {
        return gm.getActionDatabase().remove(e);
    }

    /** A source name for text that has no file yet: {@code untitled-1}, {@code untitled-2}, ... */
    String newUntitledSource() {
        return "untitled-" + (++untitled);
    }

    // ------------------------------------------------------------------ definitions as text

    /**
     * The definition of an entry: a script's as loaded, a primitive's roles, conditions and effects
     * with an empty body (for reading only).
     */
    static ActionDefinition definitionOf(ActionEntry e) {
        if (e instanceof ScriptEntry) {
            return ((ScriptEntry) e).getDefinition();
        }
        // settings at their defaults stay unwritten (null), as in a script that does not mention them
        return new ActionDefinition(e.getName(), e.getDescription(), e.getInputs(), e.getReturns(),
                e.getBenefit() == 0.0 ? null : e.getBenefit(), e.getCost() == 0.0 ? null : e.getCost(),
                e.getMinUrgency() == 0.0 ? null : e.getMinUrgency(), e.getMaxUrgency() == 1.0 ? null : e.getMaxUrgency(),
                e.getTimeout() == 0L ? null : e.getTimeout(), e.getConditions(), e.getEffects(), e.getLocks(),
                e.getObserves(), e.getHooks(), List.of(), Block.EMPTY, Pos.NONE);
    }

    /** The entry as ASL text written by {@link AslWriter}; a primitive's with a comment saying what it is. */
    static String definitionText(ActionEntry e) {
        String text = AslWriter.write(definitionOf(e));
        if (e instanceof PrimitiveEntry && ((PrimitiveEntry) e).getMethod() == null) {
            return "// Primitive action of " + e.getSource() + (e.getAgent() == null ? "" : " of agent " + e.getAgent())
                    + ", run by a component in another process.\n"
                    + "// Shown as ASL for reading: its roles, conditions and effects; the body is the component's code.\n"
                    + text;
        }
        if (e instanceof PrimitiveEntry) {
            PrimitiveEntry p = (PrimitiveEntry) e;
            StringBuilder sig = new StringBuilder();
            for (Class<?> t : p.getMethod().getParameterTypes()) {
                sig.append(sig.length() == 0 ? "" : ", ").append(t.getSimpleName());
            }
            return "// Primitive action: Java method " + p.getMethod().getDeclaringClass().getName() + "."
                    + p.getMethod().getName() + "(" + sig + ")"
                    + (p.getAgent() == null ? "" : " of agent " + p.getAgent()) + ".\n"
                    + "// Shown as ASL for reading: its roles, conditions and effects; the body is Java code.\n"
                    + text;
        }
        return text;
    }

    /** The same definition under another name, with no position (it does not come from a file yet). */
    static ActionDefinition renamed(ActionDefinition d, String name) {
        return new ActionDefinition(name, d.description(), d.inputs(), d.returns(), d.benefit(), d.cost(),
                d.minUrgency(), d.maxUrgency(), d.timeout(), d.conditions(), d.effects(), d.locks(), d.observes(),
                d.hooks(), d.recovery(), d.body(), Pos.NONE);
    }

    /** {@code baseCopy}, {@code baseCopy2}, ...: the first name no entry of the database has. */
    String copyName(String base) {
        String name = base + "Copy";
        for (int i = 2; gm.getActionDatabase().hasName(name); i++) {
            name = base + "Copy" + i;
        }
        return name;
    }

    /**
     * A copy of a script entry named {@code name} (see {@link #copyName}), as ASL text written by
     * AslWriter: placed right after the original in {@code fileText} when the entry comes from
     * that text, else on its own.
     *
     * @param fileText the current text of the entry's file, or null when it has none
     */
    static ScriptText.Edit duplicate(ScriptEntry e, String name, String fileText) {
        ActionDefinition copy = renamed(e.getDefinition(), name);
        String text = AslWriter.write(copy);
        if (fileText != null && e.getDefinition().pos().line() > 0) { // Pos.equals ignores positions
            return ScriptText.insertAfter(fileText, e.getDefinition().pos(), text);
        }
        return new ScriptText.Edit(text, 0);
    }

    /**
     * The text of the entry's file without the entry's definition (the comment lines right above
     * it go too); the offset is where it was.
     *
     * @throws IllegalArgumentException when the definition is not found at its position in the text
     */
    static ScriptText.Edit deleteDefinition(ScriptEntry e, String fileText) {
        return ScriptText.remove(fileText, e.getDefinition().pos());
    }

    /** The text of a new action from the template, named {@code name}. */
    static String template(String name) {
        return "// " + name + ": say what it needs (conditions), what it achieves (effects) and what it does.\n"
                + "() = " + name + "[\"what " + name + " does\"](Symbol ?target) {\n"
                + "    conditions : {\n"
                + "        pre : reachable(?actor, ?target);\n"
                + "    }\n"
                + "    effects : {\n"
                + "        success : done(?actor, ?target);\n"
                + "    }\n"
                + "    op:log(\"info\", \"" + name + " ?target\");\n"
                + "}\n";
    }

    /** {@code newAction}, {@code newAction2}, ...: a name for a new action no entry has. */
    String newActionName() {
        String name = "newAction";
        for (int i = 2; gm.getActionDatabase().hasName(name); i++) {
            name = "newAction" + i;
        }
        return name;
    }

    // ------------------------------------------------------------------ writing files

    /**
     * Writes the definitions of script entries to a new file with {@link AslWriter}; primitives
     * are left out (they have no ASL body). The text is loaded back first: nothing is written if it
     * would not load.
     *
     * @throws IllegalArgumentException when no script entry is given, or the written text does not load
     */
    ExportResult export(List<ActionEntry> entries, Path file) {
        List<ActionDefinition> defs = new ArrayList<>();
        List<ActionEntry> skipped = new ArrayList<>();
        for (ActionEntry e : entries) {
            if (e instanceof ScriptEntry) {
                defs.add(((ScriptEntry) e).getDefinition());
            } else {
                skipped.add(e);
            }
        }
        if (defs.isEmpty()) {
            throw new IllegalArgumentException("nothing to export: primitives are Java methods and have no ASL text");
        }
        String text = AslWriter.writeFile(defs);
        verify(text, file);
        write(file, text);
        return new ExportResult(file, defs.size(), skipped);
    }

    /** Writes text to a file as it is and loads it into the Action Database. */
    SaveResult saveFile(Path file, String text) {
        write(file, text);
        return new SaveResult(file, true, loadText(text, sourceOf(file)));
    }

    /**
     * Saves the definitions written in {@code text} (a tab that has no file yet) to {@code file}
     * through {@link AslWriter}, after what the file holds when {@code append}; then loads the
     * file and drops the entries of {@code oldSource}. Text with an error is not written: the
     * result holds its problems.
     */
    SaveResult saveDefinitions(String text, String oldSource, Path file, boolean append) {
        String source = sourceOf(file);
        LoadResult parsed = gm.getLoader().load(text, source);
        if (!parsed.ok()) {
            return new SaveResult(file, false, parsed);
        }
        String written = AslWriter.writeFile(parsed.definitions());
        String full = written;
        if (append && Files.isRegularFile(file)) {
            full = ScriptText.append(read(file), written).text();
        }
        verify(full, file);
        write(file, full);
        if (oldSource != null && !oldSource.equals(source)) {
            gm.getActionDatabase().removeSource(oldSource);
            lastResults.remove(oldSource);
            resultsVersion++;
        }
        return new SaveResult(file, true, loadText(full, source));
    }

    /** A new, empty script file (its folders made); false when it exists. */
    boolean createFile(Path file) {
        if (Files.exists(file)) {
            return false;
        }
        try {
            if (file.getParent() != null) {
                Files.createDirectories(file.getParent());
            }
            Files.writeString(file, "", StandardCharsets.UTF_8);
            return true;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    static String read(Path file) {
        try {
            return Files.readString(file, StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    private static void write(Path file, String text) {
        try {
            if (file.toAbsolutePath().getParent() != null) {
                Files.createDirectories(file.toAbsolutePath().getParent());
            }
            Files.writeString(file, text, StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** Throws when text written from definitions would not load back (never expected: AslWriter round-trips). */
    private void verify(String text, Path file) {
        LoadResult back = gm.getLoader().load(text, file.toString());
        if (!back.ok()) {
            throw new IllegalArgumentException("the written text would not load: " + back.errors().get(0));
        }
    }

    private static Path pathOf(String source) {
        try {
            return Path.of(source);
        } catch (InvalidPathException e) {
            return null;
        }
    }

    private static Path normal(Path p) {
        return p.toAbsolutePath().normalize();
    }
}
