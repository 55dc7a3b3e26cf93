package io.goalmanager.service;

import org.eclipse.jetty.util.Callback;
import org.eclipse.jetty.util.thread.Scheduler;

import java.lang.invoke.MethodHandles;
import java.lang.invoke.VarHandle;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;

/** The end of an answer's write: completes Jetty's callback, logs, counts the request done. */
final class AnswerWritten implements Callback {
    private final Request request;
    private final ServiceContext ctx;
    private final int status;
    private final long bytes;
    // a field changed through a handle: one object fewer per answer than an AtomicBoolean
    private static final VarHandle OVER;

    static {
        try {
            OVER = MethodHandles.lookup().findVarHandle(AnswerWritten.class, "over", boolean.class);
        } catch (ReflectiveOperationException e) {
            throw new ExceptionInInitializerError(e);
        }
    }

    private volatile boolean over;
    private volatile Scheduler.Task watchdog;

    AnswerWritten(Request request, ServiceContext ctx, int status, long bytes) {
        this.request = request;
        this.ctx = ctx;
        this.status = status;
        this.bytes = bytes;
    }

    /** Most answers are written at once; a pending one gets the write time. */
    void watch() {
        if (over) {
            return;
        }
        watchdog = ctx.scheduler().schedule(() -> {
            if (!over) {
                request.endPoint().close(new TimeoutException("client did not read its answer within "
                        + ctx.config().writeTimeoutMillis() + " ms"));
            }
        }, ctx.config().writeTimeoutMillis(), TimeUnit.MILLISECONDS);
        if (over) {
            watchdog.cancel();
        }
    }

    @Override
    public void succeeded() {
        if (OVER.compareAndSet(this, false, true)) {
            cancelWatchdog();
            request.completion().succeeded();
            request.log(status, bytes, null);
            request.finish();
        }
    }

    @Override
    public void failed(Throwable x) {
        if (OVER.compareAndSet(this, false, true)) {
            cancelWatchdog();
            // the client closed the connection, or did not read in time: no error page, the connection ends
            request.completion().failed(new org.eclipse.jetty.server.Request.Handler.AbortException(x));
            request.log(status, -1, null);
            request.finish();
        }
    }

    private void cancelWatchdog() {
        Scheduler.Task t = watchdog;
        if (t != null) {
            t.cancel();
        }
    }
}
