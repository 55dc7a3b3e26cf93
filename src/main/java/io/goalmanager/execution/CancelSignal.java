package io.goalmanager.execution;

/** The goal is being cancelled: unwinds every action (running their finally blocks and cancel hooks). Not catchable by scripts except with {@code catch(CANCEL)}, which cleans up and lets the cancel go on. */
public final class CancelSignal extends RuntimeException {
    public CancelSignal() {
        super("cancelled", null, false, false);
    }
}
