package io.goalmanager.state;

import io.goalmanager.fol.Term;

/** One entry of the state history: what changed, when, and what caused it. */
public final class StateChange {
    /** Whether a fact was added or removed. */
    public enum Kind { ASSERT, RETRACT }

    private final long sequence;
    private final long timeMillis;
    private final Kind kind;
    private final Term fact;
    private final ChangeCause cause;

    public StateChange(long sequence, long timeMillis, Kind kind, Term fact, ChangeCause cause) {
        this.sequence = sequence;
        this.timeMillis = timeMillis;
        this.kind = kind;
        this.fact = fact;
        this.cause = cause;
    }

    /** Increasing number of this change within its StateMachine (1 for the first). */
    public long getSequence() {
        return sequence;
    }

    /** Wall-clock time of the change (epoch milliseconds). */
    public long getTimeMillis() {
        return timeMillis;
    }

    public Kind getKind() {
        return kind;
    }

    public Term getFact() {
        return fact;
    }

    public ChangeCause getCause() {
        return cause;
    }

    @Override
    public String toString() {
        return "#" + sequence + " " + (kind == Kind.ASSERT ? "+" : "-") + fact + " (" + cause + ")";
    }
}
