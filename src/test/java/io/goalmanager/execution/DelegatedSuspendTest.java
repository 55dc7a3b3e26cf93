package io.goalmanager.execution;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.db.PrimitiveEntry;
import io.goalmanager.db.PrimitiveInvoker;
import io.goalmanager.goal.GoalStatus;
import io.goalmanager.testsupport.ScriptRun;
import org.junit.jupiter.api.Test;

import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicReference;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * A suspendable call of a primitive in another process pauses whenever its goal is suspended,
 * also when the suspension comes while the call is being started (after the component was asked,
 * before the goal's thread registered the call): on virtual threads that thread can be unmounted
 * right there, and the component went on stepping while its goal showed SUSPENDED.
 */
class DelegatedSuspendTest {

    /** A remote call as the interpreter sees it: counts the pauses and resumptions asked of it. */
    static final class PausableCall extends CompletableFuture<Object> implements PrimitiveInvoker.Call {
        final AtomicInteger suspends = new AtomicInteger();
        final AtomicInteger resumes = new AtomicInteger();

        @Override
        public boolean isSuspendable() {
            return true;
        }

        @Override
        public void suspend() {
            suspends.incrementAndGet();
        }

        @Override
        public void resume() {
            resumes.incrementAndGet();
        }
    }

    @Test
    void aSuspensionWhileTheCallStartsStillPausesIt() {
        AtomicReference<PausableCall> started = new AtomicReference<>();
        try (GoalManagerImpl gm = GoalManagerImpl.builder().build()) {
            PrimitiveInvoker invoker = (goalId, actor, args) -> {
                PausableCall c = new PausableCall();
                started.set(c);
                // the suspension arrives after the component was asked, before the call is registered
                assertThat(gm.suspendGoal(goalId)).isTrue();
                return c;
            };
            gm.getActionDatabase().add(new PrimitiveEntry("scan", null, List.of(), List.of(), List.of(), List.of(),
                    0, 0, 0, List.of(), List.of(), "test", null, invoker));
            long id = gm.submitGoal("scan(self)");
            assertThat(ScriptRun.await(() -> gm.getGoalStatus(id) == GoalStatus.SUSPENDED, 10_000))
                    .as("goal suspended, is %s", gm.getGoalStatus(id)).isTrue();
            PausableCall c = started.get();
            assertThat(c.suspends.get()).as("the running call was asked to pause").isEqualTo(1);
            assertThat(c.resumes.get()).isZero();

            assertThat(gm.resumeGoal(id)).isTrue();
            assertThat(ScriptRun.await(() -> c.resumes.get() == 1, 10_000)).as("the call was asked to go on").isTrue();
            c.complete(null);
            assertThat(gm.joinOnGoal(id, 10_000)).isEqualTo(GoalStatus.SUCCEEDED);
        }
    }
}
