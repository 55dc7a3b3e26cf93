package io.goalmanager.cli;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.goal.GoalInfo;
import io.goalmanager.goal.GoalStatus;

import java.io.PrintStream;
import java.util.ArrayList;
import java.util.EnumMap;
import java.util.List;
import java.util.Map;
import java.util.stream.Collectors;

/** Stopping the goals of a long-running Goal Manager, and saying how it went. */
final class GoalShutdown {
    private GoalShutdown() {
    }

    /**
     * Cancels every goal that has not ended, waits up to {@code millis} for them to end (their
     * {@code finally} blocks and {@code onInterrupt} hooks run meanwhile), and prints the outcome.
     *
     * @return the ids of goals still not ended after the wait
     */
    static List<Long> cancelAll(GoalManagerImpl gm, long millis, PrintStream err, String why) {
        List<Long> open = new ArrayList<>();
        for (GoalInfo g : gm.getGoals()) {
            if (!g.status().isTerminated()) {
                open.add(g.id());
            }
        }
        if (open.isEmpty()) {
            err.println("goal-manager: stopping (" + why + "): no unfinished goals");
            err.flush();
            return open;
        }
        err.println("goal-manager: stopping (" + why + "): cancelling " + open.size()
                + (open.size() == 1 ? " unfinished goal" : " unfinished goals"));
        err.flush();
        long start = System.currentTimeMillis();
        gm.getBasicGoalManager().cancelAll(millis);
        long took = System.currentTimeMillis() - start;
        Map<GoalStatus, Integer> outcome = new EnumMap<>(GoalStatus.class);
        List<Long> stuck = new ArrayList<>();
        for (long id : open) {
            GoalStatus s = gm.getGoalStatus(id);
            if (s.isTerminated()) {
                outcome.merge(s, 1, Integer::sum);
            } else {
                stuck.add(id);
            }
        }
        String counts = outcome.entrySet().stream()
                .map(e -> e.getValue() + " " + e.getKey().name().toLowerCase(java.util.Locale.ROOT))
                .collect(Collectors.joining(", "));
        if (stuck.isEmpty()) {
            err.println("goal-manager: " + (open.size() == 1 ? "the unfinished goal" : "all " + open.size() + " unfinished goals")
                    + " ended in " + took + " ms"
                    + (counts.isEmpty() ? "" : " (" + counts + ")"));
        } else {
            err.println("goal-manager: " + stuck.size() + " of " + open.size() + " goals did not end within "
                    + millis + " ms and are abandoned: " + stuck.stream().map(String::valueOf)
                    .collect(Collectors.joining(", ")) + (counts.isEmpty() ? "" : "; the others ended (" + counts + ")"));
        }
        err.flush();
        return stuck;
    }
}
