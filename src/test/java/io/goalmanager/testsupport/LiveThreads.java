package io.goalmanager.testsupport;

import java.util.List;

/**
 * The names of the live threads whose names start with a prefix: how the tests check that a Goal
 * Manager, a service or an executor started and stopped the threads it names.
 */
public final class LiveThreads {
    private LiveThreads() {
    }

    /** The names of the live threads named {@code prefix...}, in no particular order. */
    public static List<String> named(String prefix) {
        return Thread.getAllStackTraces().keySet().stream().filter(Thread::isAlive).map(Thread::getName)
                .filter(n -> n.startsWith(prefix)).toList();
    }
}
