package io.goalmanager.testsupport;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.execution.ContextRecord;
import io.goalmanager.goal.Goal;
import io.goalmanager.goal.GoalStatus;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * The planning tests' worlds (the scripts under {@code src/test/resources/asl/planner}): opens Goal
 * Managers on them and closes them all at the end of a test; reads plans out of context trees.
 */
public final class PlannerWorlds implements AutoCloseable {
    public static final Path DIR = Path.of("src/test/resources/asl/planner");
    public static final Path BLOCKS = DIR.resolve("blocks.asl");
    public static final Path HOUSEHOLD = DIR.resolve("household.asl");
    public static final Path HOUSE = DIR.resolve("house.pl");

    private final List<GoalManagerImpl> opened = new ArrayList<>();

    @Override
    public void close() {
        opened.forEach(GoalManagerImpl::close);
        opened.clear();
    }

    /** Builds {@code b}; closed with this. */
    public GoalManagerImpl open(GoalManagerImpl.Builder b) {
        return adopt(b.build());
    }

    /** Closes {@code gm} with this; returns it. */
    public GoalManagerImpl adopt(GoalManagerImpl gm) {
        opened.add(gm);
        return gm;
    }

    /** The household: rooms, doors, the robot. */
    public GoalManagerImpl household() {
        return open(GoalManagerImpl.builder().dbFile(HOUSEHOLD).beliefInit(HOUSE));
    }

    /** Blocks a, b on the table, c on a; the arm is free. */
    public GoalManagerImpl blocks(GoalManagerImpl.Builder b) {
        GoalManagerImpl gm = open(b.dbFile(BLOCKS));
        for (String f : List.of("ontable(a)", "ontable(b)", "on(c,a)", "clear(c)", "clear(b)", "handempty(self)")) {
            gm.getStateMachine().assertFact(f);
        }
        return gm;
    }

    /** Waits (bounded) for the goal to end. */
    public static GoalStatus run(GoalManagerImpl gm, long id) {
        return gm.joinOnGoal(id, 20_000);
    }

    /** The children of a node as {@code TEXT STATUS}. */
    public static List<String> children(ContextRecord r) {
        List<String> out = new ArrayList<>();
        for (ContextRecord c : r.getChildren()) {
            out.add(c.getText() + " " + c.getStatus());
        }
        return out;
    }

    /** The plan nodes under a goal's top level. */
    public static List<ContextRecord> planNodes(Goal g) {
        List<ContextRecord> out = new ArrayList<>();
        for (ContextRecord c : g.getContextTree().getChildren()) {
            if (c.getKind() == ContextRecord.Kind.PLAN) {
                out.add(c);
            }
        }
        return out;
    }
}
