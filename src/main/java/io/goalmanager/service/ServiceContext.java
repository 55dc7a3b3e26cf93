package io.goalmanager.service;

import com.fasterxml.jackson.databind.ObjectMapper;
import io.goalmanager.GoalManagerImpl;
import org.apache.logging.log4j.Logger;
import org.eclipse.jetty.util.thread.Scheduler;

import java.util.concurrent.Executor;

/**
 * What the parts of one {@link AgentService} share: the Goal Manager it serves, its settings, its
 * JSON mapper, its server's threads ({@code executor}) and timer ({@code scheduler}), and its logger.
 * Each service has its own; nothing here is shared between servers.
 */
record ServiceContext(GoalManagerImpl gm, ServiceConfig config, ObjectMapper json, Executor executor,
                      Scheduler scheduler, Logger accessLog, InFlight inFlight) {

    /**
     * Runs {@code task} on the server's threads, never on the caller's (a goal thread must not write to
     * clients). False once the server has stopped: the task did not run.
     */
    boolean dispatch(Runnable task) {
        try {
            executor.execute(task);
            return true;
        } catch (java.util.concurrent.RejectedExecutionException e) {
            return false;
        }
    }
}
