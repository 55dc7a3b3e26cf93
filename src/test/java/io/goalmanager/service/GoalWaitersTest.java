package io.goalmanager.service;

import io.goalmanager.action.ActionStatus;
import io.goalmanager.goal.ExecutionType;
import io.goalmanager.goal.GoalInfo;
import io.goalmanager.goal.GoalStatus;
import org.apache.logging.log4j.LogManager;
import org.eclipse.jetty.util.thread.ScheduledExecutorScheduler;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.Executor;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;

import static org.assertj.core.api.Assertions.assertThat;

/** Which thread answers a parked long poll: the goal's end, the parking request's own thread, or the timer's dispatch. */
class GoalWaitersTest {
    private final AtomicInteger dispatched = new AtomicInteger();
    private final List<Thread> answeredOn = new CopyOnWriteArrayList<>();
    private final List<GoalInfo> answers = new CopyOnWriteArrayList<>();
    private ScheduledExecutorScheduler scheduler;
    private GoalWaiters waiters;

    @BeforeEach
    void start() throws Exception {
        scheduler = new ScheduledExecutorScheduler("goal-waiters-test-timer", true);
        scheduler.start();
        Executor serverThreads = task -> {
            dispatched.incrementAndGet();
            Thread t = new Thread(task, "goal-waiters-test-server");
            t.start();
        };
        ServiceContext ctx = new ServiceContext(null, null, null, serverThreads, scheduler,
                LogManager.getLogger(GoalWaitersTest.class), new InFlight());
        waiters = new GoalWaiters(ctx);
    }

    @AfterEach
    void stop() throws Exception {
        waiters.releaseAll();
        scheduler.stop();
    }

    private void answer(GoalInfo ended) {
        answeredOn.add(Thread.currentThread());
        answers.add(ended);
    }

    private static GoalInfo ended(long id) {
        return new GoalInfo(id, "step()", "self", ExecutionType.ACT, GoalStatus.SUCCEEDED, ActionStatus.SUCCESS, null,
                1000, 1000, 1001);
    }

    @Test
    void aGoalThatEndedWhileItsRequestParkedIsAnsweredAtOnceOnTheRequestsThread() {
        waiters.await(7, 10_000, () -> true, this::answer);

        assertThat(answeredOn).containsExactly(Thread.currentThread());
        assertThat(answers).containsExactly((GoalInfo) null); // read from the goal by the answer itself
        assertThat(dispatched).hasValue(0);
        assertThat(waiters.size()).isZero();
    }

    @Test
    void aParkedRequestIsAnsweredOnceByItsGoalsEndOnTheEndingThread() {
        waiters.await(8, 10_000, () -> false, this::answer);
        assertThat(waiters.size()).isEqualTo(1);

        GoalInfo end = ended(8);
        waiters.goalChanged(end);
        waiters.goalChanged(end);

        assertThat(answeredOn).containsExactly(Thread.currentThread());
        assertThat(answers).containsExactly(end);
        assertThat(dispatched).hasValue(0);
        assertThat(waiters.size()).isZero();
    }

    @Test
    void aRequestWhoseWaitRunsOutIsAnsweredOnTheServersThreads() throws Exception {
        CountDownLatch answered = new CountDownLatch(1);
        waiters.await(9, 50, () -> false, ended -> {
            answer(ended);
            answered.countDown();
        });

        assertThat(answered.await(10, TimeUnit.SECONDS)).isTrue();
        assertThat(dispatched).hasValue(1);
        assertThat(answeredOn).extracting(Thread::getName).containsExactly("goal-waiters-test-server");
        assertThat(answers).containsExactly((GoalInfo) null);
        assertThat(waiters.size()).isZero();
    }
}
