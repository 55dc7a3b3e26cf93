package io.goalmanager.execution;

import java.lang.reflect.Method;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.ThreadFactory;

/**
 * JDK 21's virtual threads, reached by reflection: the project compiles for Java 17, so
 * {@code Thread.ofVirtual()} and {@code Executors.newThreadPerTaskExecutor} are looked up at run
 * time and are absent on older JDKs ({@link #available()}).
 */
final class VirtualThreadApi {
    private static final Method OF_VIRTUAL = find(Thread.class, "ofVirtual");

    private VirtualThreadApi() {
    }

    /** Whether this JVM has virtual threads (JDK 21 and newer). */
    static boolean available() {
        return OF_VIRTUAL != null;
    }

    /** A factory of virtual threads named {@code prefixN}, N from 1. */
    static ThreadFactory factory(String prefix) {
        try {
            Object builder = OF_VIRTUAL.invoke(null);
            Class<?> builderType = Class.forName("java.lang.Thread$Builder");
            builder = builderType.getMethod("name", String.class, long.class).invoke(builder, prefix, 1L);
            return (ThreadFactory) builderType.getMethod("factory").invoke(builder);
        } catch (ReflectiveOperationException e) {
            throw new IllegalStateException("cannot make virtual threads", e);
        }
    }

    /** An executor that starts a virtual thread per task, named {@code prefixN}. */
    static ExecutorService perTaskExecutor(String prefix) {
        try {
            Method m = Executors.class.getMethod("newThreadPerTaskExecutor", ThreadFactory.class);
            return (ExecutorService) m.invoke(null, factory(prefix));
        } catch (ReflectiveOperationException e) {
            throw new IllegalStateException("cannot make virtual threads", e);
        }
    }

    private static Method find(Class<?> c, String method) {
        try {
            return c.getMethod(method);
        } catch (NoSuchMethodException e) {
            return null;
        }
    }
}
