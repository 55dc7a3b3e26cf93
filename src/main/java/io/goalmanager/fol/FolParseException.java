package io.goalmanager.fol;

/** Malformed predicate text: says where (1-based column) and what was expected. */
public class FolParseException extends IllegalArgumentException {
    private final String text;
    private final int column;
    private final String problem;

    public FolParseException(String text, int column, String problem) {
        super("cannot parse \"" + text + "\" at column " + column + ": " + problem);
        this.text = text;
        this.column = column;
        this.problem = problem;
    }

    /** The text that did not parse. */
    public String getText() {
        return text;
    }

    /** 1-based column of the problem. */
    public int getColumn() {
        return column;
    }

    /** What is wrong, without the position. */
    public String getProblem() {
        return problem;
    }
}
