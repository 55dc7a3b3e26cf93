package edu.tufts.hrilab.util;

/**
 * A stand-in, written for this project's tests, for the one static method of DIARC's utility
 * class that its ASL test scripts call: a user's class on the class path.
 */
public final class Util {
    private Util() {
    }

    /** Sleeps {@code millis} milliseconds. */
    public static void Sleep(long millis) throws InterruptedException {
        Thread.sleep(millis);
    }
}
