package io.goalmanager.execution;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.fol.Symbol;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * A goal's registry of blocked threads: a signal interrupts the threads blocked under its target
 * (every one for a cancel), and a thread registered twice (nested waits) stays registered for
 * the outer wait when the inner one ends.
 */
class BlockedThreadsTest {
    private final GoalManagerImpl gm = GoalManagerImpl.builder().build();
    private final ActionInterpreter interp = new ActionInterpreter(gm.getEnvironment(), 1, "g",
            gm.getEnvironment().getState(), false, new Symbol("self"));
    private final ActionContext root = interp.getRootContext();
    private final ActionContext inner = interp.openScope(root, ContextRecord.Kind.PLAN, "inner");
    private final BlockedThreads blocked = new BlockedThreads();
    private final Thread me = Thread.currentThread();

    @AfterEach
    void close() {
        Thread.interrupted();
        gm.close();
    }

    @Test
    void aSignalInterruptsOnlyTheThreadsBlockedUnderItsTarget() {
        blocked.add(me, root);
        blocked.interrupt(inner);
        assertThat(Thread.interrupted()).as("blocked above the target").isFalse();
        blocked.interrupt(root);
        assertThat(Thread.interrupted()).isTrue();
        blocked.interrupt(null);
        assertThat(Thread.interrupted()).as("a cancel reaches every one").isTrue();
    }

    @Test
    void theInnerOfTwoRegistrationsEndsWithoutTheOuter() {
        blocked.add(me, root);
        blocked.add(me, inner);
        blocked.remove(me, inner);
        blocked.interrupt(root);
        assertThat(Thread.interrupted()).as("the outer wait is still registered").isTrue();
        blocked.remove(me, root);
        blocked.interrupt(null);
        assertThat(Thread.interrupted()).as("nothing registered").isFalse();
    }

    @Test
    void removingWhatIsNotRegisteredChangesNothing() {
        Thread other = new Thread(() -> { }, "blocked-threads-test-other");
        blocked.add(other, root);
        blocked.add(me, inner);
        blocked.remove(me, root);
        blocked.remove(other, inner);
        blocked.interrupt(inner);
        assertThat(Thread.interrupted()).isTrue();
        assertThat(other.isInterrupted()).as("not blocked under the inner scope").isFalse();
        blocked.remove(me, inner);
        blocked.interrupt(root);
        assertThat(Thread.interrupted()).isFalse();
    }
}
