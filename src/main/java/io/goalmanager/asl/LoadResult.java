package io.goalmanager.asl;

import io.goalmanager.asl.ast.ActionDefinition;

import java.util.List;

/**
 * What loading one script gave: its definitions (none when there is an error: a file with an
 * error loads nothing) and every problem found, errors and warnings, in position order.
 */
public record LoadResult(String source, List<ActionDefinition> definitions, List<AslProblem> problems) {
    public LoadResult {
        definitions = List.copyOf(definitions);
        problems = List.copyOf(problems);
    }

    /** True when the file has no error (warnings allowed). */
    public boolean ok() {
        return problems.stream().noneMatch(AslProblem::isError);
    }

    public List<AslProblem> errors() {
        return problems.stream().filter(AslProblem::isError).toList();
    }

    public List<AslProblem> warnings() {
        return problems.stream().filter(p -> !p.isError()).toList();
    }
}
