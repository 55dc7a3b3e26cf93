package io.goalmanager.goal;

import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Variable;
import io.goalmanager.testsupport.ScriptRun;
import org.junit.jupiter.api.Disabled;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import java.time.Duration;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ThreadLocalRandom;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicLongArray;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;

/**
 * 2,000 goals submitted from 8 threads while other threads cancel, suspend and resume them at
 * random. Every goal ends in exactly one terminal status, the belief holds exactly the effects of
 * the goals that succeeded, and no thread outlives close().
 */
@Tag("stress")
class StressTest {
    private static final int GOALS = 2_000;
    private static final int SUBMITTERS = 8;

    private static final String SCRIPT = """
            () = job(int ?n) {
              effects : {
                success : done(?n);
              }
              !r = op:%(?n, 7);
              op:sleep(2);
              if (op:==(!r, 0)) {
                exit(FAIL, unlucky(?n));
              }
              for (!i = 0; !i lt 3; !i ++) {
                !x = op:+(!i, ?n);
              }
              op:sleep(1);
            }
            """;

    @Test
    void goalsUnderRandomCancelSuspendAndResume() {
        assertTimeoutPreemptively(Duration.ofSeconds(60), () -> stress(false));
    }

    @Test
    void listenersSeeExactlyOneTerminalEventPerGoal() {
        assertTimeoutPreemptively(Duration.ofSeconds(60), () -> stress(true));
    }

    /** @param strict whether to demand exactly one terminal event per goal (else: all terminal events agree) */
    private void stress(boolean strict) throws Exception {
        String agent = "stress" + System.nanoTime();
        String prefix = "gm-" + agent + "-";
        ScriptRun run = ScriptRun.with().script(SCRIPT).configure(b -> b.agentName(agent)).start();
        Map<Long, List<GoalStatus>> events = new ConcurrentHashMap<>();
        Map<Long, Integer> numberOf = new ConcurrentHashMap<>();
        AtomicLongArray ids = new AtomicLongArray(GOALS);
        AtomicInteger submitted = new AtomicInteger();
        AtomicInteger cancels = new AtomicInteger();
        AtomicInteger suspends = new AtomicInteger();
        AtomicBoolean submitting = new AtomicBoolean(true);
        List<Throwable> errors = new CopyOnWriteArrayList<>();
        try {
            run.gm().addGoalListener(g -> events.computeIfAbsent(g.id(), k -> new CopyOnWriteArrayList<>())
                    .add(g.status()));
            List<Thread> threads = new ArrayList<>();
            CountDownLatch go = new CountDownLatch(1);
            for (int s = 0; s < SUBMITTERS; s++) {
                int first = s;
                threads.add(new Thread(() -> {
                    try {
                        go.await();
                        for (int n = first; n < GOALS; n += SUBMITTERS) {
                            long id = run.submit("job(" + n + ")");
                            numberOf.put(id, n);
                            ids.set(submitted.getAndIncrement(), id);
                            if (n % 50 == 0) {
                                Thread.sleep(1);
                            }
                        }
                    } catch (Throwable t) {
                        errors.add(t);
                    }
                }, "stress-submitter-" + s));
            }
            for (int c = 0; c < 2; c++) {
                threads.add(new Thread(() -> {
                    ThreadLocalRandom rnd = ThreadLocalRandom.current();
                    try {
                        go.await();
                        while (submitting.get()) {
                            int k = submitted.get();
                            if (k > 0) {
                                long id = ids.get(rnd.nextInt(k));
                                Integer n = numberOf.get(id);
                                // only every third job is ever cancelled: the others must reach their own end
                                if (id > 0 && n != null && n % 3 == 0 && run.gm().cancelGoal(id)) {
                                    cancels.incrementAndGet();
                                }
                            }
                            Thread.sleep(0, 200_000);
                        }
                    } catch (Throwable t) {
                        errors.add(t);
                    }
                }, "stress-canceller-" + c));
            }
            for (int c = 0; c < 2; c++) {
                threads.add(new Thread(() -> {
                    ThreadLocalRandom rnd = ThreadLocalRandom.current();
                    try {
                        go.await();
                        while (submitting.get()) {
                            int k = submitted.get();
                            if (k > 0) {
                                long id = ids.get(rnd.nextInt(k));
                                if (id > 0 && run.gm().suspendGoal(id)) {
                                    suspends.incrementAndGet();
                                    Thread.sleep(0, rnd.nextInt(500_000));
                                    run.gm().resumeGoal(id);
                                }
                                long other = ids.get(rnd.nextInt(k));
                                if (other > 0) {
                                    run.gm().resumeGoal(other);
                                }
                            }
                            Thread.sleep(0, 200_000);
                        }
                    } catch (Throwable t) {
                        errors.add(t);
                    }
                }, "stress-suspender-" + c));
            }
            for (Thread t : threads) {
                t.start();
            }
            go.countDown();
            for (Thread t : threads.subList(0, SUBMITTERS)) {
                t.join();
            }
            // let the cancellers and suspenders work on the last goals for a moment
            Thread.sleep(200);
            submitting.set(false);
            for (Thread t : threads) {
                t.join();
            }
            assertThat(errors).isEmpty();
            assertThat(submitted.get()).isEqualTo(GOALS);

            // whatever a suspender left suspended goes on now; then every goal must end
            long deadline = System.currentTimeMillis() + 40_000;
            for (int i = 0; i < GOALS; i++) {
                long id = ids.get(i);
                while (!run.gm().getGoalStatus(id).isTerminated() && System.currentTimeMillis() < deadline) {
                    run.gm().resumeGoal(id);
                    run.gm().joinOnGoal(id, 50);
                }
            }

            // joinOnGoal may return a moment before the listeners heard of the end
            ScriptRun.await(() -> events.values().stream()
                    .allMatch(l -> l.stream().anyMatch(GoalStatus::isTerminated)), 5_000);
            List<GoalInfo> infos = run.gm().getGoals();
            assertThat(infos).hasSize(GOALS);
            Map<String, Integer> byStatus = new java.util.TreeMap<>();
            Set<Integer> succeeded = new HashSet<>();
            for (GoalInfo info : infos) {
                assertThat(info.status().isTerminated()).as("goal %d %s is terminal", info.id(), info.goal()).isTrue();
                List<GoalStatus> terminal = events.get(info.id()).stream().filter(GoalStatus::isTerminated).toList();
                if (strict) {
                    assertThat(terminal).as("terminal events of goal %d", info.id()).containsExactly(info.status());
                } else {
                    assertThat(terminal).as("terminal events of goal %d", info.id()).isNotEmpty()
                            .allMatch(t -> t == info.status());
                }
                assertThat(events.get(info.id()).get(events.get(info.id()).size() - 1))
                        .as("the terminal event of goal %d is its last", info.id()).isEqualTo(info.status());
                byStatus.merge(info.status().name(), 1, Integer::sum);
                int n = numberOf.get(info.id());
                if (info.status() == GoalStatus.SUCCEEDED) {
                    succeeded.add(n);
                }
                if (n % 3 != 0) {
                    // never cancelled; suspends and resumes must not change how it ends
                    assertThat(info.status()).as("job(%d)", n)
                            .isEqualTo(n % 7 == 0 ? GoalStatus.FAILED : GoalStatus.SUCCEEDED);
                } else {
                    assertThat(info.status()).as("job(%d)", n).isIn(GoalStatus.CANCELED,
                            n % 7 == 0 ? GoalStatus.FAILED : GoalStatus.SUCCEEDED);
                }
            }
            // the mix, shown only when one of these fails
            String mix = "stress: " + byStatus + ", " + cancels.get() + " cancels, " + suspends.get() + " suspends";
            assertThat(byStatus.getOrDefault("CANCELED", 0)).as(mix).isPositive();
            assertThat(cancels.get()).as(mix).isPositive();
            assertThat(suspends.get()).as(mix).isPositive();

            Set<Integer> inBelief = new HashSet<>();
            for (Map<Variable, Symbol> b : run.gm().getStateMachine().query("done(X)")) {
                inBelief.add(Integer.parseInt(b.get(new Variable("X")).getName()));
            }
            assertThat(inBelief).as("the belief holds exactly the effects of the goals that succeeded")
                    .isEqualTo(succeeded);
        } finally {
            submitting.set(false);
            run.close();
        }
        assertThat(CloseTest.liveThreads(prefix, 3_000)).as("threads alive after close").isEmpty();
    }
}
