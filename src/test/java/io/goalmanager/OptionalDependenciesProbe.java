package io.goalmanager;

import io.goalmanager.editor.GoalManagerEditor;
import io.goalmanager.execution.ContextRecord;
import io.goalmanager.goal.GoalInfo;

/**
 * Run by {@link OptionalDependenciesTest} in a JVM whose class path lacks the optional
 * dependencies (PDDL4J, RSyntaxTextArea): prints what a goal, a goal that needs a plan and the
 * editor do there, one {@code key: value} line each.
 */
public final class OptionalDependenciesProbe {
    private OptionalDependenciesProbe() {
    }

    public static void main(String[] args) {
        for (String c : new String[] {"fr.uga.pddl4j.planners.statespace.hsp.HSP", "org.fife.ui.rsyntaxtextarea.RSyntaxTextArea"}) {
            try {
                Class.forName(c);
                System.out.println("present: " + c);
            } catch (ClassNotFoundException e) {
                System.out.println("absent: " + c);
            }
        }
        try (GoalManagerImpl gm = GoalManagerImpl.builder().build()) {
            gm.loadScriptText("""
                    () = openDoor() {
                        effects : { success : open(door); }
                    }
                    () = enter() {
                        conditions : { pre : open(door); }
                        effects : { success : inside(?actor); }
                    }
                    """, "probe.asl");
            long plain = gm.submitGoal("openDoor(self)");
            System.out.println("plain goal: " + gm.joinOnGoal(plain, 20_000));
            gm.getStateMachine().retractFact("open(door)");
            long planned = gm.submitGoal("inside(self)");
            System.out.println("planned goal: " + gm.joinOnGoal(planned, 20_000));
            GoalInfo info = gm.getGoals().get(1);
            System.out.println("planned fail condition: " + info.failCondition());
            print(gm.getGoal(planned).getContextTree(), "tree: ");
            try {
                GoalManagerEditor.open(gm, () -> { });
                System.out.println("editor: opened");
            } catch (IllegalStateException e) {
                System.out.println("editor: " + e.getMessage());
            } catch (RuntimeException | LinkageError e) {
                System.out.println("editor: unexpected " + e);
            }
        }
    }

    private static void print(ContextRecord r, String prefix) {
        System.out.println(prefix + r);
        for (ContextRecord c : r.getChildren()) {
            print(c, prefix + "  ");
        }
    }
}
