package io.goalmanager.cli;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.goal.GoalInfo;
import io.goalmanager.goal.GoalStatus;

import java.nio.file.Path;

/**
 * Run by {@link OutOfMemoryTest} in a child JVM with a small heap: goals that exhaust the heap,
 * each followed by goals that need the memory back, a busy goal to cancel and a quick goal.
 * Prints one {@code RESULT goal status actionStatus failCondition} line per goal.
 */
final class OutOfMemoryChild {
    private OutOfMemoryChild() {
    }

    public static void main(String[] args) {
        try (GoalManagerImpl gm = GoalManagerImpl.builder().dbFile(Path.of(args[0])).build()) {
            for (String goal : new String[] {"grow()", "fillTo(1000000)", "growViaArgument()", "fillTo(1000000)",
                    "quick()"}) {
                report(gm, goal, gm.submitGoal(goal));
            }
            long busy = gm.submitGoal("busy()");
            long deadline = System.currentTimeMillis() + 10_000;
            while (gm.getGoalStatus(busy) != GoalStatus.ACTIVE && System.currentTimeMillis() < deadline) {
                sleep(5);
            }
            gm.cancelGoal(busy);
            report(gm, "busy()", busy);
        }
        System.out.flush();
        System.exit(0);
    }

    private static void report(GoalManagerImpl gm, String goal, long id) {
        GoalStatus s = gm.joinOnGoal(id, 60_000);
        GoalInfo info = gm.getBasicGoalManager().getGoal(id).info();
        System.out.println("RESULT " + goal + " " + s + " " + info.actionStatus() + " " + info.failCondition());
        System.out.flush();
    }

    private static void sleep(long ms) {
        try {
            Thread.sleep(ms);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
