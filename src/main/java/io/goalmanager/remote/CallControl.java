package io.goalmanager.remote;

/**
 * What a primitive running for a remote Goal Manager can ask about its call. Outside a remote
 * call (the same component registered in the Goal Manager's own process) every method returns at
 * once, so a component written with it runs in both places unchanged.
 *
 * <pre>{@code
 * @Action
 * public void scan(int rows) throws InterruptedException {
 *     for (int r = 0; r < rows; r++) {
 *         CallControl.pausePoint();   // waits here while the goal is suspended
 *         scanRow(r);
 *     }
 * }
 * }</pre>
 *
 * Suspension reaches only actions attached as suspendable ({@link RemoteComponent.Builder#suspendable}).
 * A cancel interrupts the thread running the call, as for any primitive.
 */
public final class CallControl {
    private static final ThreadLocal<RunningCall> CURRENT = new ThreadLocal<>();

    private CallControl() {
    }

    /**
     * Returns at once unless the Goal Manager suspended the goal of the call running on this
     * thread; then waits until it is resumed.
     *
     * @throws InterruptedException when the call is cancelled (also while it waits)
     */
    public static void pausePoint() throws InterruptedException {
        RunningCall c = CURRENT.get();
        if (c != null) {
            c.awaitNotPaused();
        } else if (Thread.interrupted()) {
            throw new InterruptedException();
        }
    }

    /** True when the Goal Manager suspended the goal of the call running on this thread. */
    public static boolean isSuspended() {
        RunningCall c = CURRENT.get();
        return c != null && c.isPaused();
    }

    /** The id of the goal the call running on this thread belongs to, or -1 outside a remote call. */
    public static long goalId() {
        RunningCall c = CURRENT.get();
        return c == null ? -1 : c.goalId();
    }

    static void enter(RunningCall c) {
        CURRENT.set(c);
    }

    static void exit() {
        CURRENT.remove();
    }
}
