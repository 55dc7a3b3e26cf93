package io.goalmanager.goal;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ConcurrentLinkedQueue;

import static org.assertj.core.api.Assertions.assertThat;

class GoalTableTest {
    private static Goal goal(long id) {
        return new Goal(id, new Predicate("g", new Symbol("n" + id)), new Symbol("self"), ExecutionType.ACT, null);
    }

    @Test
    void findsEveryGoalByIdAndListsThemInIdOrder() {
        GoalTable t = new GoalTable();
        for (long id = 1; id <= 5_000; id++) {
            t.put(goal(id));
        }
        assertThat(t.get(1).getId()).isEqualTo(1);
        assertThat(t.get(1024).getId()).isEqualTo(1024);
        assertThat(t.get(1025).getId()).isEqualTo(1025);
        assertThat(t.get(5_000).getId()).isEqualTo(5_000);
        assertThat(t.get(5_001)).isNull();
        assertThat(t.get(0)).isNull();
        List<Goal> all = t.all();
        assertThat(all).hasSize(5_000);
        for (int i = 0; i < all.size(); i++) {
            assertThat(all.get(i).getId()).isEqualTo(i + 1);
        }
    }

    @Test
    void forgetsTheOldestEndedGoalsBeyondTheRetentionAndKeepsTheRunningOnes() {
        GoalTable t = new GoalTable();
        int n = 10_000;
        for (long id = 1; id <= n; id++) {
            t.put(goal(id));
        }
        t.put(goal(n + 1)); // never ends
        // they end in an order other than their ids': the even ones first
        List<Long> order = new ArrayList<>();
        for (long id = 2; id <= n; id += 2) {
            order.add(id);
        }
        for (long id = 1; id <= n; id += 2) {
            order.add(id);
        }
        for (long id : order) {
            t.ended(id, 100);
        }
        // the last 100 to end are the odd ids 9801..9999; every even one is forgotten
        assertThat(t.get(2)).isNull();
        assertThat(t.get(10_000)).isNull();
        assertThat(t.get(9_799)).isNull();
        assertThat(t.get(9_801)).isNotNull();
        assertThat(t.get(9_999)).isNotNull();
        assertThat(t.get(n + 1)).isNotNull();
        assertThat(t.all()).extracting(Goal::getId).hasSize(101).first().isEqualTo(9_801L);
        // the chunks whose goals were all forgotten are dropped; new goals still find room
        for (long id = n + 2; id <= n + 3_000; id++) {
            t.put(goal(id));
        }
        assertThat(t.get(n + 3_000).getId()).isEqualTo(n + 3_000);
        assertThat(t.all()).hasSize(101 + 2_999);
    }

    @Test
    void goalsAddedFromManyThreadsAreAllFound() throws InterruptedException {
        GoalTable t = new GoalTable();
        java.util.concurrent.atomic.AtomicLong ids = new java.util.concurrent.atomic.AtomicLong();
        ConcurrentLinkedQueue<Long> missing = new ConcurrentLinkedQueue<>();
        Thread[] threads = new Thread[4];
        for (int k = 0; k < threads.length; k++) {
            threads[k] = new Thread(() -> {
                for (int i = 0; i < 20_000; i++) {
                    long id = ids.incrementAndGet();
                    t.put(goal(id));
                    if (t.get(id) == null) {
                        missing.add(id);
                    }
                    t.ended(id, 1_000);
                }
            }, "goal-table-test-" + k);
            threads[k].start();
        }
        for (Thread th : threads) {
            th.join();
        }
        assertThat(missing).isEmpty();
        assertThat(t.all()).hasSize(1_000);
    }

    @Test
    void aGoalManagerForgetsEndedGoalsBeyondItsRetention() {
        try (GoalManagerImpl gm = GoalManagerImpl.builder().goalRetention(3).build()) {
            assertThat(gm.loadScriptText("() = tick(Symbol ?n) { op:+(1, 1); }", "t.asl").ok()).isTrue();
            long[] ids = new long[6];
            for (int i = 0; i < ids.length; i++) {
                ids[i] = gm.submitGoal("tick(self,g" + i + ")");
                assertThat(gm.joinOnGoal(ids[i], 10_000)).isEqualTo(GoalStatus.SUCCEEDED);
            }
            assertThat(gm.getGoalStatus(ids[0])).isEqualTo(GoalStatus.UNKNOWN);
            assertThat(gm.getGoalStatus(ids[2])).isEqualTo(GoalStatus.UNKNOWN);
            assertThat(gm.getGoalStatus(ids[3])).isEqualTo(GoalStatus.SUCCEEDED);
            assertThat(gm.getGoals()).extracting(GoalInfo::id).containsExactly(ids[3], ids[4], ids[5]);
        }
    }

    @Test
    void aGoalRetentionBelowOneIsRefusedWithAClearMessage() {
        org.assertj.core.api.Assertions.assertThatThrownBy(() -> io.goalmanager.GoalManagerImpl.builder().goalRetention(0))
                .isInstanceOf(IllegalArgumentException.class)
                .hasMessage("goalRetention must be at least 1: 0 (the last ended goal is always remembered)");
    }
}
