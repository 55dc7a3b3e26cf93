package io.goalmanager.asl;

/** A problem found while loading a script, printed as {@code FILE:LINE:COLUMN: message}. */
public record AslProblem(String source, int line, int column, Severity severity, String message) {
    /** Errors stop the file from loading; warnings do not. */
    public enum Severity { ERROR, WARNING }

    public boolean isError() {
        return severity == Severity.ERROR;
    }

    @Override
    public String toString() {
        return source + ":" + line + ":" + column + ": " + (isError() ? "" : "warning: ") + message;
    }
}
