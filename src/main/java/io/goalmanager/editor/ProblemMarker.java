package io.goalmanager.editor;

import io.goalmanager.asl.AslProblem;

/**
 * A problem of the text being edited, placed in the document: what the loader said, at its line
 * and column, and the character range to underline.
 *
 * @param line   1-based, as the loader reports it
 * @param column 1-based, as the loader reports it
 * @param offset character offset in the text of the underlined range
 * @param length characters underlined (at least 1 unless the text is empty)
 */
record ProblemMarker(AslProblem.Severity severity, int line, int column, int offset, int length, String message) {
    boolean isError() {
        return severity == AslProblem.Severity.ERROR;
    }

    @Override
    public String toString() {
        return line + ":" + column + ": " + (isError() ? "" : "warning: ") + message;
    }
}
