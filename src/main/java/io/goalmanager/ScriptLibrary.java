package io.goalmanager;

import io.goalmanager.asl.AslLoader;
import io.goalmanager.asl.LoadResult;
import io.goalmanager.asl.ast.ActionDefinition;
import io.goalmanager.db.ActionDatabase;
import io.goalmanager.db.ScriptEntry;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;

/**
 * The scripts of a Goal Manager: loads files, folders and text with its loader, installs what
 * loaded into its Action Database (a source replaces its earlier entries), keeps every result.
 */
final class ScriptLibrary {
    private final AslLoader loader;
    private final ActionDatabase db;
    private final List<LoadResult> loadResults = new ArrayList<>();
    private final List<Path> scriptRoots = new ArrayList<>();

    ScriptLibrary(AslLoader loader, ActionDatabase db) {
        this.loader = loader;
        this.db = db;
    }

    /**
     * Loads a script file, or every {@code .asl} file under a folder. A file with an error loads
     * nothing; its entries (if loaded before) stay as they were. Returns one result per file.
     */
    List<LoadResult> loadScripts(Path path) {
        List<LoadResult> out = new ArrayList<>();
        if (Files.isDirectory(path)) {
            synchronized (scriptRoots) {
                scriptRoots.add(path);
            }
            try (Stream<Path> files = Files.walk(path)) {
                for (Path f : (Iterable<Path>) files.filter(p -> p.toString().endsWith(".asl")).sorted()::iterator) {
                    out.add(loadScriptFile(f));
                }
            } catch (IOException e) {
                throw new java.io.UncheckedIOException(e);
            }
        } else {
            synchronized (scriptRoots) {
                scriptRoots.add(path);
            }
            out.add(loadScriptFile(path));
        }
        return out;
    }

    private LoadResult loadScriptFile(Path file) {
        LoadResult r = loader.load(file);
        install(r);
        return r;
    }

    /** Loads script text (from the API or the editor) under the name {@code source}. */
    LoadResult loadScriptText(String text, String source) {
        LoadResult r = loader.load(text, source);
        install(r);
        return r;
    }

    private void install(LoadResult r) {
        synchronized (loadResults) {
            loadResults.add(r);
        }
        if (!r.ok()) {
            return;
        }
        db.removeSource(r.source());
        for (ActionDefinition d : r.definitions()) {
            db.add(new ScriptEntry(d, r.source()));
        }
    }

    /** Every load result so far (files that failed included). */
    List<LoadResult> getLoadResults() {
        synchronized (loadResults) {
            return new ArrayList<>(loadResults);
        }
    }

    /** The script files and folders given to load ({@code -dbfile}). */
    List<Path> getScriptRoots() {
        synchronized (scriptRoots) {
            return new ArrayList<>(scriptRoots);
        }
    }
}
