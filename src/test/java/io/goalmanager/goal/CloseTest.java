package io.goalmanager.goal;

import io.goalmanager.testsupport.ScriptRun;
import io.goalmanager.testsupport.TestRobot;
import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;

import static org.assertj.core.api.Assertions.assertThat;

/** close(): cancels and joins everything, and no thread it started stays alive. */
class CloseTest {
    private static final String SCRIPT = """
            () = sleeper() {
              try {
                op:log("info", "sleeping");
                op:sleep(20000);
              } finally {
                op:log("info", "cleanup");
              }
            }
            () = worker() {
              act:work(20000);
            }
            () = asyncs() {
              !a = async { op:sleep(20000); }
              !b = async { act:work(20000); }
              op:log("info", "asyncs started");
              join(!a);
            }
            () = stepper() {
              for (!i = 0; !i lt 1000; !i ++) {
                op:log("info", "stepper !i");
                op:sleep(20);
              }
            }
            () = quick() {
              op:log("info", "quick");
            }
            """;

    /** Live threads whose name starts with {@code prefix}, after a grace period for them to end. */
    static List<String> liveThreads(String prefix, long graceMillis) {
        long deadline = System.currentTimeMillis() + graceMillis;
        List<String> live;
        do {
            live = new ArrayList<>();
            for (Thread t : Thread.getAllStackTraces().keySet()) {
                if (t.isAlive() && t.getName().startsWith(prefix)) {
                    live.add(t.getName() + " " + t.getState());
                }
            }
            if (live.isEmpty()) {
                return live;
            }
            ScriptRun.sleep(20);
        } while (System.currentTimeMillis() < deadline);
        return live;
    }

    @Test
    void closeCancelsAndJoinsEveryGoalAndStopsEveryThread() {
        String agent = "closer" + System.nanoTime();
        String prefix = "gm-" + agent + "-";
        TestRobot robot = new TestRobot();
        ScriptRun run = ScriptRun.with().script(SCRIPT).component(robot).configure(b -> b.agentName(agent)).start();
        Map<Long, List<GoalStatus>> seen = new ConcurrentHashMap<>();
        run.gm().addGoalListener(g -> seen.computeIfAbsent(g.id(), k -> new CopyOnWriteArrayList<>()).add(g.status()));
        List<Long> ids = new ArrayList<>();
        try {
            ids.add(run.submit("sleeper()"));
            ids.add(run.submit("worker()"));
            ids.add(run.submit("asyncs()"));
            long suspended = run.submit("stepper()");
            ids.add(suspended);
            assertThat(run.awaitMessage("sleeping", 5_000)).isTrue();
            assertThat(run.awaitMessage("asyncs started", 5_000)).isTrue();
            assertThat(run.awaitMessage("stepper 1", 5_000)).isTrue();
            assertThat(robot.awaitWorkStarted(5_000)).isTrue();
            run.gm().suspendGoal(suspended);
            assertThat(run.awaitStatus(suspended, GoalStatus.SUSPENDED, 2_000)).isTrue();
            long done = run.goal("quick()").id();
            assertThat(liveThreads(prefix, 0)).as("the goal manager's threads carry its name").isNotEmpty();

            long t0 = System.nanoTime();
            run.close();
            long ms = (System.nanoTime() - t0) / 1_000_000;
            assertThat(ms).as("close does not wait for the 20 s sleeps").isLessThan(5_000);

            for (long id : ids) {
                assertThat(run.gm().getGoalStatus(id)).as("goal " + id).isEqualTo(GoalStatus.CANCELED);
                assertThat(seen.get(id).stream().filter(GoalStatus::isTerminated)).containsExactly(GoalStatus.CANCELED);
            }
            assertThat(run.gm().getGoalStatus(done)).isEqualTo(GoalStatus.SUCCEEDED);
            assertThat(run.messages()).contains("cleanup");
            assertThat(liveThreads(prefix, 2_000)).as("threads alive after close").isEmpty();
        } finally {
            run.close();
        }
    }

    @Test
    void closingTwiceIsHarmlessAndAClosedGoalManagerRunsNothing() {
        String agent = "closer" + System.nanoTime();
        ScriptRun run = ScriptRun.with().script(SCRIPT).configure(b -> b.agentName(agent)).start();
        run.goal("quick()");
        run.close();
        run.close();
        long id;
        try {
            id = run.submit("quick()");
        } catch (IllegalStateException e) {
            id = -1; // refusing new goals is fine
        }
        if (id > 0) {
            assertThat(run.gm().joinOnGoal(id, 1_000)).isIn(GoalStatus.CANCELED, GoalStatus.FAILED);
        }
        assertThat(run.messages()).containsExactly("quick");
        assertThat(liveThreads("gm-" + agent + "-", 2_000)).isEmpty();
    }

    @Test
    void everyThreadTheGoalManagerStartsCarriesItsName() {
        String agent = "namer" + System.nanoTime();
        java.util.Set<Thread> before = new java.util.HashSet<>(Thread.getAllStackTraces().keySet());
        TestRobot robot = new TestRobot();
        List<String> foreign = new ArrayList<>();
        try (ScriptRun run = ScriptRun.with().script(SCRIPT + """
                () = timed() {
                  timeout = 100;
                  op:sleep(2000);
                }
                """).component(robot).configure(b -> b.agentName(agent)).start()) {
            long w = run.submit("worker()");
            long a = run.submit("asyncs()");
            assertThat(run.awaitMessage("asyncs started", 5_000)).isTrue();
            assertThat(robot.awaitWorkStarted(5_000)).isTrue();
            run.goal("timed()");
            for (int i = 0; i < 20; i++) {
                run.submit("quick()");
            }
            run.goal("quick()");
            for (Thread t : Thread.getAllStackTraces().keySet()) {
                if (!before.contains(t) && t.isAlive() && !t.getName().startsWith("gm-" + agent + "-")
                        && !t.getName().startsWith("ForkJoinPool.commonPool")) {
                    foreign.add(t.getName());
                }
            }
            run.gm().cancelGoal(w);
            run.gm().cancelGoal(a);
        }
        assertThat(foreign).as("threads started while the goal manager ran, without its name").isEmpty();
    }
}
