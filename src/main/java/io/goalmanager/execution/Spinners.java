package io.goalmanager.execution;

import java.lang.invoke.MethodHandles;
import java.lang.invoke.VarHandle;

/**
 * What a {@link GoalExecutor}'s idle workers write: how many spin for a task, and the credit that
 * decides whether they spin at all. Padded to a line of its own: every {@code execute()} reads
 * {@link #spinning}, and a line that the workers also wrote per task (as when these were fields of
 * the pool beside the queue's) moved between the cores with every goal.
 */
final class Spinners extends SpinnersFields {
    @SuppressWarnings("unused")
    private long q0, q1, q2, q3, q4, q5, q6, q7;

    Spinners(int credit) {
        this.credit = credit;
    }

    void add(int delta) {
        SPINNING.getAndAdd(this, delta);
    }
}

/** Padding before the fields. */
abstract class SpinnersPad {
    @SuppressWarnings("unused")
    private long p0, p1, p2, p3, p4, p5, p6, p7;
}

abstract class SpinnersFields extends SpinnersPad {
    static final VarHandle SPINNING;

    static {
        try {
            SPINNING = MethodHandles.lookup().findVarHandle(SpinnersFields.class, "spinning", int.class);
        } catch (ReflectiveOperationException e) {
            throw new ExceptionInInitializerError(e);
        }
    }

    /** Workers spinning for a task now. */
    volatile int spinning;
    // Spinning pays while goals come back to back; when spins keep missing (goals at a steady
    // trickle, as from HTTP clients) it only burns a core the submitters need. A heuristic: racy
    // plain updates are fine (a lost update spins once more or once less).
    /** Spins that may still miss before idle workers stop spinning. */
    int credit;
    /** Idle turns without a spin, to spin once in a while even without credit. */
    int idleTurns;
}
