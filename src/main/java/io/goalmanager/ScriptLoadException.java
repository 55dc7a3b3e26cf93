package io.goalmanager;

import io.goalmanager.asl.AslProblem;
import io.goalmanager.asl.LoadResult;

import java.util.ArrayList;
import java.util.List;

/** Scripts that did not load; the message lists every error as {@code FILE:LINE:COLUMN: message}. */
public class ScriptLoadException extends RuntimeException {
    private final List<LoadResult> results;

    public ScriptLoadException(List<LoadResult> results) {
        super(describe(results));
        this.results = List.copyOf(results);
    }

    /** The results of the files that did not load. */
    public List<LoadResult> getResults() {
        return results;
    }

    /** Every error of those files. */
    public List<AslProblem> getErrors() {
        List<AslProblem> out = new ArrayList<>();
        for (LoadResult r : results) {
            out.addAll(r.errors());
        }
        return out;
    }

    private static String describe(List<LoadResult> results) {
        StringBuilder sb = new StringBuilder();
        for (LoadResult r : results) {
            for (AslProblem p : r.errors()) {
                if (sb.length() > 0) {
                    sb.append('\n');
                }
                sb.append(p);
            }
        }
        return sb.toString();
    }
}
