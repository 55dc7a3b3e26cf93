package io.goalmanager.editor;

import io.goalmanager.asl.AslLoader;
import io.goalmanager.asl.AslProblem;
import io.goalmanager.asl.LoadResult;
import io.goalmanager.asl.ScriptChecker;
import io.goalmanager.asl.ast.ActionDefinition;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.function.Predicate;

/**
 * The problems of script text as the real {@link AslLoader} sees them, turned into markers placed
 * in the text; calls of actions that neither the text nor the Action Database define are warnings
 * (as with {@code -check}). Safe to call from any thread.
 */
final class ScriptChecks {
    private final AslLoader loader;
    private final Predicate<String> knownAction;

    /**
     * @param loader      the Goal Manager's loader (its class loader and operator checks)
     * @param knownAction tells whether an action name is defined elsewhere (the database); null: no check
     */
    ScriptChecks(AslLoader loader, Predicate<String> knownAction) {
        this.loader = loader;
        this.knownAction = knownAction;
    }

    /** Loads {@code text} as {@code source} without installing it; problems in position order. */
    List<ProblemMarker> check(String text, String source) {
        LoadResult r = loader.load(text, source);
        List<AslProblem> problems = new ArrayList<>(r.problems());
        if (knownAction != null && r.ok()) {
            Set<String> own = new HashSet<>();
            for (ActionDefinition d : r.definitions()) {
                own.add(d.name());
            }
            problems.addAll(ScriptChecker.undefinedActions(r, n -> own.contains(n) || knownAction.test(n)));
        }
        return markers(text, problems);
    }

    /** Places problems of {@code text} in it. */
    static List<ProblemMarker> markers(String text, List<AslProblem> problems) {
        TextPositions pos = new TextPositions(text);
        List<ProblemMarker> out = new ArrayList<>(problems.size());
        for (AslProblem p : problems) {
            int line = Math.max(1, Math.min(p.line(), pos.lineCount()));
            int offset = pos.offset(line, Math.max(1, p.column()));
            int length = tokenLength(text, offset);
            if (length == 0 && offset > pos.lineStart(line)) {
                // at the end of a line (a missing ';' or '}'): underline the last character instead
                offset--;
                length = 1;
            }
            out.add(new ProblemMarker(p.severity(), p.line(), p.column(), offset, length, p.message()));
        }
        out.sort(Comparator.comparingInt(ProblemMarker::offset));
        return out;
    }

    /** Length of the word (or single character) at {@code offset}; 0 at a line end. */
    private static int tokenLength(String text, int offset) {
        if (offset >= text.length() || text.charAt(offset) == '\n' || text.charAt(offset) == '\r') {
            return 0;
        }
        char c = text.charAt(offset);
        int e = offset;
        if (Character.isJavaIdentifierPart(c) || c == '?' || c == '!') {
            e++;
            while (e < text.length() && Character.isJavaIdentifierPart(text.charAt(e))) {
                e++;
            }
            return e - offset;
        }
        if (c == '"') {
            e++;
            while (e < text.length() && text.charAt(e) != '"' && text.charAt(e) != '\n') {
                e += text.charAt(e) == '\\' ? 2 : 1;
            }
            return Math.min(e + 1, text.length()) - offset;
        }
        return 1;
    }
}
