package io.goalmanager.service;

import io.goalmanager.goal.GoalInfo;
import org.apache.logging.log4j.LogManager;
import org.apache.logging.log4j.Logger;
import org.eclipse.jetty.io.CyclicTimeouts;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Iterator;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;

/**
 * Long polls ({@code ?wait=MS}) without a thread each: a waiting request is parked here and answered
 * when its goal ends (told by the goal listener) or its time is up (told by the timer), whichever
 * comes first.
 *
 * <p>A request told by its goal's end is answered on the thread that ended the goal, from the snapshot
 * its listener got: Jetty's write never blocks (a client that does not read gets the write time, then
 * its connection is closed), so the goal thread only encodes a few hundred bytes and hands them to the
 * socket, and no server thread has to be woken for it (on two cores, a wake-up costs about as much as
 * the answer). A goal that ended while its request parked (before its goal thread could see the
 * waiter) is answered at once by the parking request's own thread. Timeouts and the service's stop
 * answer on the server's threads, reading the goal then.
 */
final class GoalWaiters {
    /** The answer of a parked request. */
    interface Answer {
        /**
         * Answers without blocking: {@code ended} is the goal as it ended when told by its end (on the goal's
         * thread), else null (on a server thread: read the goal now).
         */
        void send(GoalInfo ended);
    }

    private static final Logger LOG = LogManager.getLogger(GoalWaiters.class);
    private final ServiceContext ctx;
    // most goals have one waiter: a small array per goal, changed only inside the map's atomic compute
    private final Map<Long, Waiter[]> byGoal = new ConcurrentHashMap<>();
    // one timer for every parked request, set for the earliest deadline: a request parked with the same
    // wait as those before it (the common case) schedules nothing, and one answered cancels nothing
    private final CyclicTimeouts<Waiter> deadlines;

    GoalWaiters(ServiceContext ctx) {
        this.ctx = ctx;
        this.deadlines = new CyclicTimeouts<>(ctx.scheduler()) {
            @Override
            protected Iterator<Waiter> iterator() {
                return parked().iterator();
            }

            @Override
            protected boolean onExpired(Waiter w) {
                w.fire(null, false); // its deadline is then "never": it is gone from the map
                return false;
            }
        };
    }

    /**
     * Parks {@code answer} until goal {@code id} is terminal or {@code millis} pass. {@code terminal}
     * is asked after parking, so that a goal ending meanwhile is not missed.
     */
    void await(long id, long millis, java.util.function.BooleanSupplier terminal, Answer answer) {
        Waiter w = new Waiter(id, answer, System.nanoTime() + TimeUnit.MILLISECONDS.toNanos(millis));
        byGoal.compute(id, (k, ws) -> {
            if (ws == null) {
                return new Waiter[] {w};
            }
            Waiter[] more = Arrays.copyOf(ws, ws.length + 1);
            more[ws.length] = w;
            return more;
        });
        deadlines.schedule(w);
        if (terminal.getAsBoolean()) {
            // ended while it parked (its goal thread found no waiter yet): answered here, on the
            // request's own thread, which is free to write now; a dispatch would wake a pool thread for it
            w.fire(null, true);
        }
    }

    /** Told of every goal change: a terminal one answers its waiters. Quick: runs on goal threads. */
    void goalChanged(GoalInfo g) {
        if (!g.status().isTerminated() || byGoal.isEmpty()) {
            return;
        }
        Waiter[] ws = byGoal.remove(g.id());
        if (ws != null) {
            for (Waiter w : ws) {
                w.fire(g, true);
            }
        }
    }

    /** Number of parked requests. */
    int size() {
        int n = 0;
        for (Waiter[] ws : byGoal.values()) {
            n += ws.length;
        }
        return n;
    }

    /** Answers every parked request now (the service is stopping), and stops the deadlines' timer. */
    void releaseAll() {
        deadlines.destroy();
        for (Waiter w : parked()) {
            w.fire(null, false);
        }
    }

    /** The requests parked now, copied (answering one changes the map). */
    private List<Waiter> parked() {
        List<Waiter> all = new ArrayList<>();
        for (Waiter[] ws : byGoal.values()) {
            all.addAll(Arrays.asList(ws));
        }
        return all;
    }

    private final class Waiter implements CyclicTimeouts.Expirable {
        private final long id;
        private final Answer answer;
        private final long deadline;
        private final AtomicBoolean done = new AtomicBoolean();

        Waiter(long id, Answer answer, long deadline) {
            this.id = id;
            this.answer = answer;
            this.deadline = deadline;
        }

        @Override
        public long getExpireNanoTime() {
            return done.get() ? Long.MAX_VALUE : deadline;
        }

        /**
         * Answers once; {@code ended}: the goal's end as its listener was told, else null; {@code here}:
         * on this thread (the goal's, or the request's own), else on the server's threads.
         */
        void fire(GoalInfo ended, boolean here) {
            if (!done.compareAndSet(false, true)) {
                return;
            }
            // atomic per goal: a newcomer is either in the array seen here or makes a new one
            byGoal.computeIfPresent(id, (k, ws) -> {
                int i = Arrays.asList(ws).indexOf(this);
                if (i < 0) {
                    return ws;
                }
                if (ws.length == 1) {
                    return null;
                }
                Waiter[] fewer = new Waiter[ws.length - 1];
                System.arraycopy(ws, 0, fewer, 0, i);
                System.arraycopy(ws, i + 1, fewer, i, ws.length - i - 1);
                return fewer;
            });
            if (here && ended == null) {
                answer.send(null); // on the request's own thread, in its handler: a failure is its 500
                return;
            }
            if (here) {
                // told by the goal's end: answer from its snapshot right here (a write that never blocks);
                // a failure must not reach the goal's listener loop (the event stream and other waiters come next)
                try {
                    answer.send(ended);
                } catch (RuntimeException e) {
                    LOG.error("answering the long poll of goal {} failed", id, e);
                }
                return;
            }
            if (!ctx.dispatch(() -> answer.send(null))) {
                answer.send(null); // the pool is gone (stopping): answer here, the connection is closing anyway
            }
        }
    }
}
