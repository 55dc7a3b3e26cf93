package io.goalmanager.execution;

import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;

/**
 * {@link VirtualMachineError}s in goals (out of memory, stack overflow, an internal JVM error): they
 * fail the whole goal, never just a step that a script could catch, and the Goal Manager goes on.
 */
public final class VmErrors {
    private VmErrors() {
    }

    /** The goal's fail condition naming the error: {@code error("java.lang.OutOfMemoryError","Java heap space")}. */
    public static Predicate condition(VirtualMachineError e) {
        String msg = e.getMessage() == null ? "" : e.getMessage();
        return new Predicate("error", new Symbol(e.getClass().getName()), new Symbol(msg));
    }

    /** Throws {@code t} when it is a VirtualMachineError (to reach the goal), else returns. */
    static void rethrowIfFatal(Throwable t) {
        if (t instanceof VirtualMachineError) {
            throw (VirtualMachineError) t;
        }
    }
}
