package io.goalmanager.state;

/**
 * Who changed the state: the goal and action whose effect it was, or an external source
 * ({@code goalId} 0) such as the API, a {@code .pl} file or a test.
 */
public final class ChangeCause {
    /** A change made from outside any goal. */
    public static final ChangeCause EXTERNAL = new ChangeCause(0, "external");

    private final long goalId;
    private final Object source;

    public ChangeCause(long goalId, String source) {
        this.goalId = goalId;
        this.source = source;
    }

    /**
     * A cause whose text is made only when asked for (from the supplier), so that recording a
     * change costs no string building.
     */
    public ChangeCause(long goalId, java.util.function.Supplier<String> source) {
        this.goalId = goalId;
        this.source = source;
    }

    /** The goal whose action made the change, 0 when none. */
    public long getGoalId() {
        return goalId;
    }

    /** The action (as it was called) or other source of the change. */
    public String getSource() {
        return source instanceof java.util.function.Supplier
                ? String.valueOf(((java.util.function.Supplier<?>) source).get()) : String.valueOf(source);
    }

    @Override
    public String toString() {
        return goalId == 0 ? getSource() : "goal " + goalId + ": " + getSource();
    }
}
