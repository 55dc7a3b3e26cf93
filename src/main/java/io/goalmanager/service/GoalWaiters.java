package io.goalmanager.service;

import io.goalmanager.goal.GoalInfo;
import org.eclipse.jetty.util.thread.Scheduler;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;

/**
 * Long polls ({@code ?wait=MS}) without a thread each: a waiting request is parked here and answered
 * when its goal ends (told by the goal listener) or its time is up (told by the timer), whichever
 * comes first. The answer is written on the server's threads, never on the goal thread that ended the goal.
 */
final class GoalWaiters {
    private final ServiceContext ctx;
    private final Map<Long, Set<Waiter>> byGoal = new ConcurrentHashMap<>();

    GoalWaiters(ServiceContext ctx) {
        this.ctx = ctx;
    }

    /**
     * Parks {@code answer} until goal {@code id} is terminal or {@code millis} pass. {@code terminal}
     * is asked after parking, so that a goal ending meanwhile is not missed.
     */
    void await(long id, long millis, java.util.function.BooleanSupplier terminal, Runnable answer) {
        Waiter w = new Waiter(id, answer);
        byGoal.computeIfAbsent(id, k -> ConcurrentHashMap.newKeySet()).add(w);
        w.timeout = ctx.scheduler().schedule(w::fire, millis, TimeUnit.MILLISECONDS);
        if (terminal.getAsBoolean()) {
            w.fire();
        }
    }

    /** Told of every goal change: a terminal one answers its waiters. Quick: runs on goal threads. */
    void goalChanged(GoalInfo g) {
        if (!g.status().isTerminated() || byGoal.isEmpty()) {
            return;
        }
        Set<Waiter> ws = byGoal.remove(g.id());
        if (ws != null) {
            for (Waiter w : ws) {
                w.fire();
            }
        }
    }

    /** Number of parked requests. */
    int size() {
        int n = 0;
        for (Set<Waiter> s : byGoal.values()) {
            n += s.size();
        }
        return n;
    }

    /** Answers every parked request now (the service is stopping). */
    void releaseAll() {
        List<Waiter> all = new ArrayList<>();
        for (Set<Waiter> s : byGoal.values()) {
            all.addAll(s);
        }
        for (Waiter w : all) {
            w.fire();
        }
    }

    private final class Waiter {
        private final long id;
        private final Runnable answer;
        private final AtomicBoolean done = new AtomicBoolean();
        private volatile Scheduler.Task timeout;

        Waiter(long id, Runnable answer) {
            this.id = id;
            this.answer = answer;
        }

        void fire() {
            if (!done.compareAndSet(false, true)) {
                return;
            }
            Scheduler.Task t = timeout;
            if (t != null) {
                t.cancel();
            }
            Set<Waiter> s = byGoal.get(id);
            if (s != null) {
                s.remove(this); // an empty set stays until the goal ends: removing it could lose a newcomer
            }
            if (!ctx.dispatch(answer)) {
                answer.run(); // the pool is gone (stopping): answer here, the connection is closing anyway
            }
        }
    }
}
