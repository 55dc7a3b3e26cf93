package io.goalmanager.service;

import com.fasterxml.jackson.databind.ObjectMapper;
import io.goalmanager.GoalManagerImpl;
import org.apache.logging.log4j.Logger;

import java.util.concurrent.ScheduledExecutorService;

/**
 * What the parts of one {@link AgentService} share: the Goal Manager it serves, its settings, its
 * JSON mapper, threads and logger. Each service has its own; nothing here is shared between servers.
 */
record ServiceContext(GoalManagerImpl gm, ServiceConfig config, ObjectMapper json, WorkerPool pool,
                      ScheduledExecutorService timer, Logger accessLog, InFlight inFlight) {
}
