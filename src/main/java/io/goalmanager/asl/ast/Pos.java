package io.goalmanager.asl.ast;

/**
 * A position in a script (1-based line and column). Positions never take part in equality, so
 * that a definition written out and parsed again equals the original.
 */
public record Pos(int line, int column) {
    /** The position of definitions that do not come from a file. */
    public static final Pos NONE = new Pos(0, 0);

    @Override
    public boolean equals(Object o) {
        return o instanceof Pos;
    }

    @Override
    public int hashCode() {
        return 0;
    }

    @Override
    public String toString() {
        return line + ":" + column;
    }
}
