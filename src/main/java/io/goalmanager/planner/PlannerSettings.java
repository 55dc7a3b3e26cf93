package io.goalmanager.planner;

import java.nio.file.Path;
import java.util.Locale;

/**
 * How the Goal Manager plans ({@code -planner}, {@code -plantimeout}, {@code -maxreplans},
 * {@code -planout}; {@code GoalManagerImpl.builder().planner(...)}). Immutable.
 *
 * @param kind               which planner: {@link Kind#PDDL4J} (the default) or {@link Kind#NONE}
 * @param timeoutMillis      time bound of one planning call (translation, grounding and search)
 * @param maxReplans         how many times a goal is planned again after a step failed or the
 *                           state changed under the plan
 * @param outDir             folder the generated PDDL is written to for inspection, or null
 * @param conflictWaitMillis the longest a goal waits for the conflicting plans it was ordered
 *                           after; then it goes on from the state as it is (and replans if needed)
 */
public record PlannerSettings(Kind kind, long timeoutMillis, int maxReplans, Path outDir, long conflictWaitMillis) {
    /** Default time bound of a planning call. */
    public static final long DEFAULT_TIMEOUT_MILLIS = 2_000;
    /** Default number of replans per goal. */
    public static final int DEFAULT_MAX_REPLANS = 3;
    /** Default longest wait for conflicting plans. */
    public static final long DEFAULT_CONFLICT_WAIT_MILLIS = 30_000;

    /** The planners there are. */
    public enum Kind {
        /** No planning: a goal no single permissible action reaches fails as {@code docs/semantics.md#state-goals} says. */
        NONE,
        /** PDDL4J's HSP (A* with the FF heuristic) on a PDDL translation of the Action Database. */
        PDDL4J;

        /** {@code none} or {@code pddl4j}, in any case. */
        public static Kind parse(String text) {
            try {
                return valueOf(text.trim().toUpperCase(Locale.ROOT));
            } catch (IllegalArgumentException e) {
                throw new IllegalArgumentException("unknown planner '" + text + "' (expected none or pddl4j)");
            }
        }
    }

    public PlannerSettings {
        if (kind == null) {
            throw new IllegalArgumentException("kind");
        }
        if (timeoutMillis <= 0) {
            throw new IllegalArgumentException("the planning time bound must be positive: " + timeoutMillis);
        }
        if (maxReplans < 0) {
            throw new IllegalArgumentException("the number of replans cannot be negative: " + maxReplans);
        }
        if (conflictWaitMillis < 0) {
            throw new IllegalArgumentException("the conflict wait cannot be negative: " + conflictWaitMillis);
        }
    }

    /** PDDL4J, 2 s per planning call, 3 replans, no PDDL written out. */
    public static PlannerSettings defaults() {
        return new PlannerSettings(Kind.PDDL4J, DEFAULT_TIMEOUT_MILLIS, DEFAULT_MAX_REPLANS, null,
                DEFAULT_CONFLICT_WAIT_MILLIS);
    }

    /** No planning. */
    public static PlannerSettings none() {
        return defaults().withKind(Kind.NONE);
    }

    /** These settings with another planner. */
    public PlannerSettings withKind(Kind k) {
        return new PlannerSettings(k, timeoutMillis, maxReplans, outDir, conflictWaitMillis);
    }

    /** These settings with another time bound per planning call. */
    public PlannerSettings withTimeoutMillis(long ms) {
        return new PlannerSettings(kind, ms, maxReplans, outDir, conflictWaitMillis);
    }

    /** These settings with another number of replans per goal. */
    public PlannerSettings withMaxReplans(int n) {
        return new PlannerSettings(kind, timeoutMillis, n, outDir, conflictWaitMillis);
    }

    /** These settings writing the PDDL of every plan to {@code dir} (null: not written). */
    public PlannerSettings withOutDir(Path dir) {
        return new PlannerSettings(kind, timeoutMillis, maxReplans, dir, conflictWaitMillis);
    }

    /** These settings with another longest wait for conflicting plans. */
    public PlannerSettings withConflictWaitMillis(long ms) {
        return new PlannerSettings(kind, timeoutMillis, maxReplans, outDir, ms);
    }
}
