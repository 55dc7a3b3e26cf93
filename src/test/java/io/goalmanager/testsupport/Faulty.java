package io.goalmanager.testsupport;

import io.goalmanager.annotations.Action;
import io.goalmanager.db.CallContext;

import java.util.concurrent.atomic.AtomicInteger;

/**
 * Primitives that end in a {@link VirtualMachineError}: a real stack overflow (unbounded recursion)
 * and thrown errors standing for an exhausted heap or a broken JVM. Tests provoke a real heap
 * exhaustion in a child JVM instead (it would hit the test JVM's other threads too).
 */
public class Faulty {
    /** Calls that got to run (proves the Goal Manager goes on after a failure). */
    public final AtomicInteger fine = new AtomicInteger();

    @Action
    public int overflow() {
        return depth(0);
    }

    private static int depth(int n) {
        return depth(n + 1) + 1;
    }

    /** A stack overflow on the goal's own thread (a context primitive runs there). */
    @Action
    public int overflowInline(CallContext c) {
        return depth(0);
    }

    @Action
    public void outOfMemory() {
        throw new OutOfMemoryError("simulated heap exhaustion");
    }

    @Action
    public void internalError() {
        throw new InternalError("simulated JVM fault");
    }

    @Action
    public void fine() {
        fine.incrementAndGet();
    }

    /** Called through op:invokeStaticMethod: an error thrown out of an operator. */
    public static void throwOutOfMemory() {
        throw new OutOfMemoryError("simulated in an operator");
    }
}
