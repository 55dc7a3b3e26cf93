package io.goalmanager.docs;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.ScriptLoadException;
import io.goalmanager.annotations.Action;
import io.goalmanager.annotations.Condition;
import io.goalmanager.annotations.ConditionType;
import io.goalmanager.annotations.Effect;
import io.goalmanager.annotations.EffectType;
import io.goalmanager.asl.LoadResult;
import io.goalmanager.demo.DemoRobot;
import io.goalmanager.fol.Symbol;
import io.goalmanager.goal.ExecutionType;
import io.goalmanager.goal.Goal;
import io.goalmanager.goal.GoalInfo;
import io.goalmanager.goal.GoalStatus;

import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.TimeUnit;

/**
 * The code of {@code docs/embedding.md}: the page shows the regions between {@code docs:begin}
 * and {@code docs:end} (DocSnippetsTest checks that they match); EmbeddingExamplesTest runs them.
 */
final class EmbeddingExamples {
    private EmbeddingExamples() {
    }

    // docs:begin component
    /** A component: each @Action method is a primitive action, with the conditions and effects it declares. */
    public static class Arm {
        private final List<String> held = new CopyOnWriteArrayList<>();

        @Action
        @Condition(condition = {"reachable(?actor,?thing)"}, type = ConditionType.PRE)
        @Effect(effects = {"holding(?actor,?thing)"}, type = EffectType.SUCCESS)
        public void grab(Symbol thing) {
            held.add(thing.getName()); // talk to the hardware here; throwing fails the action
        }

        public List<String> held() {
            return held;
        }
    }
    // docs:end component

    static GoalStatus firstGoal() {
        // docs:begin first-goal
        Arm arm = new Arm();
        try (GoalManagerImpl gm = GoalManagerImpl.builder()
                .agentName("self")
                .component(arm)
                .build()) {
            gm.getStateMachine().assertFact("reachable(self,mug)");
            long id = gm.submitGoal("holding(self,mug)");   // a state to reach: grab is chosen for it
            GoalStatus status = gm.joinOnGoal(id, 10_000);   // SUCCEEDED
            System.out.println("goal " + id + " " + status + ", holding " + arm.held());
            return status;
        } // close(): cancels what still runs and stops every thread of this Goal Manager
        // docs:end first-goal
    }

    static GoalInfo fromFiles() {
        // docs:begin from-files
        try (GoalManagerImpl gm = GoalManagerImpl.builder()
                .dbFile(Path.of("scripts/demo/robot.asl"))      // a script, or a folder of .asl files
                .beliefInit(Path.of("scripts/demo/house.pl"))   // Prolog facts and rules
                .component(new DemoRobot())
                .badAction("breakDoor")                         // never run an action of this name
                .planner("none")                                // no PDDL4J planning
                .build()) {
            long id = gm.submitGoal("tidyUp(self)");
            gm.joinOnGoal(id, 60_000);
            GoalInfo info = gm.getGoals().get(0);               // status, action status, fail condition, times
            System.out.println(info.goal() + " " + info.status() + " " + info.actionStatus());
            return info;
        }
        // docs:end from-files
    }

    static List<String> listeners() throws InterruptedException {
        List<String> seen = new CopyOnWriteArrayList<>();
        // docs:begin listeners
        try (GoalManagerImpl gm = GoalManagerImpl.builder().component(new Arm()).build()) {
            // on the thread that changed the goal (a goal thread, or yours for submit): keep it short
            gm.addGoalListener(goal -> seen.add("goal " + goal.id() + " " + goal.status()));
            // every change of the belief, after it happened
            gm.getStateMachine().addListener(change -> seen.add(change.getKind() + " " + change.getFact()));
            // every op:log line of every script, with the goal it belongs to
            gm.getEnvironment().addLogListener((goalId, level, message) -> seen.add(level + " " + message));

            gm.loadScriptText("""
                    () = fetch(Symbol ?thing) {
                        op:log("info", "fetching ?thing");
                        act:grab(?thing);
                    }
                    """, "fetch.asl");
            gm.getStateMachine().assertFact("reachable(self,cup)");
            gm.joinOnGoal(gm.submitGoal("fetch(self,cup)"), 10_000);
        }
        // docs:end listeners
        return seen;
    }

    static String scriptErrors() {
        // docs:begin script-errors
        try (GoalManagerImpl gm = GoalManagerImpl.builder().build()) {
            LoadResult r = gm.loadScriptText("() = broken( {\n}\n", "broken.asl");
            if (!r.ok()) {
                r.errors().forEach(System.out::println);   // broken.asl:1:13: ...
            }
            return r.errors().get(0).toString();
        }
        // docs:end script-errors
    }

    static String buildErrors() {
        // docs:begin build-errors
        try (GoalManagerImpl gm = GoalManagerImpl.builder().dbFile(Path.of("no/such/file.asl")).build()) {
            return "built";
        } catch (ScriptLoadException e) {
            return e.getMessage();                          // no/such/file.asl:1:1: cannot read file: no such file
        }
        // docs:end build-errors
    }

    static List<String> threads() throws InterruptedException {
        List<String> names = new CopyOnWriteArrayList<>();
        // docs:begin threads
        GoalManagerImpl gm = GoalManagerImpl.builder().agentName("robot1").build();
        try {
            gm.loadScriptText("() = nap() { op:sleep(200); }", "nap.asl");
            long id = gm.submitGoal("nap(robot1)");
            TimeUnit.MILLISECONDS.sleep(50);
            Thread.getAllStackTraces().keySet().forEach(t -> names.add(t.getName())); // gm-robot1-goal-1, ...
            gm.cancelGoal(id);                              // cancelling, suspending and resuming work from any thread
        } finally {
            gm.close();                                     // bounded: a few seconds at most, even for stuck primitives
        }
        // docs:end threads
        return names;
    }

    static List<String> componentsAtRunTime() {
        // docs:begin register
        try (GoalManagerImpl gm = GoalManagerImpl.builder().agentName("robot1").build()) {
            Arm left = new Arm();
            Arm right = new Arm();
            gm.registerComponent(left, "agent:robot1");      // robot1's own grab
            gm.registerComponent(right, "agent:robot2");     // robot2's
            gm.getStateMachine().assertFact("reachable(robot2,cup)");
            gm.joinOnGoal(gm.submitGoal("holding(robot2,cup)"), 10_000);
            gm.unregisterComponent(right);                   // its actions leave the Action Database
            return right.held();                            // [cup]
        }
        // docs:end register
    }

    static List<String> simulations() {
        // docs:begin simulate
        try (GoalManagerImpl gm = GoalManagerImpl.builder()
                .component(new Arm())
                .simulatedStateRetention(1)                 // keep only the last simulated state
                .build()) {
            gm.getStateMachine().assertFact("reachable(self,mug)");
            gm.getStateMachine().assertFact("reachable(self,cup)");
            long mug = gm.submitGoal("holding(self,mug)", ExecutionType.SIMULATE);
            gm.joinOnGoal(mug, 10_000);
            boolean would = gm.getGoal(mug).getState().holds("holding(self,mug)"); // true: read it now
            long cup = gm.submitGoal("holding(self,cup)", ExecutionType.SIMULATE);
            gm.joinOnGoal(cup, 10_000);
            Goal first = gm.getGoal(mug);                   // still known: status, times, context tree
            System.out.println(first.getStatus() + " " + would + ", released " + first.isStateReleased()
                    + ", state " + first.getState());       // SUCCEEDED true, released true, state null
            return List.of(first.getStatus() + " " + would, "released " + first.isStateReleased(),
                    "state " + first.getState(), "cup kept " + !gm.getGoal(cup).isStateReleased());
        }
        // docs:end simulate
    }
}
