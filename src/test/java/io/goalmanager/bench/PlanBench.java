package io.goalmanager.bench;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.execution.ContextRecord;
import io.goalmanager.goal.Goal;
import io.goalmanager.goal.GoalPlan;
import io.goalmanager.goal.GoalStatus;

import java.util.ArrayList;
import java.util.List;

/**
 * {@code bin/bench plan}: a 10-block blocks-world goal (three towers rebuilt into three others,
 * a 20-step optimum) planned with PDDL4J and executed through the normal action life cycle.
 * Figures are medians over the runs after two warm-up runs, each in a fresh Goal Manager:
 * planning time (translation, parsing, grounding and search, as the goal's plan records it),
 * plan length, execution time (the plan's context node, first step to last); and the planning
 * time of the very first run (cold JVM). Target: planning under 1 s.
 */
public final class PlanBench implements Bench.Benchmark {
    /** The blocks world of the planner tests, without the log lines. */
    static final String SCRIPT = String.join("\n",
            "() = pickup(Symbol ?x:block) {",
            "  conditions : { pre : clear(?x); pre : ontable(?x); pre : handempty(?actor); }",
            "  effects : { success : holding(?actor, ?x); success : not(ontable(?x));",
            "              success : not(clear(?x)); success : not(handempty(?actor)); }",
            "}",
            "() = putdown(Symbol ?x:block) {",
            "  conditions : { pre : holding(?actor, ?x); }",
            "  effects : { success : ontable(?x); success : clear(?x); success : handempty(?actor);",
            "              success : not(holding(?actor, ?x)); }",
            "}",
            "() = stack(Symbol ?x:block, Symbol ?y:block) {",
            "  conditions : { pre : holding(?actor, ?x); pre : clear(?y); }",
            "  effects : { success : on(?x, ?y); success : clear(?x); success : handempty(?actor);",
            "              success : not(holding(?actor, ?x)); success : not(clear(?y)); }",
            "}",
            "() = unstack(Symbol ?x:block, Symbol ?y:block) {",
            "  conditions : { pre : on(?x, ?y); pre : clear(?x); pre : handempty(?actor); }",
            "  effects : { success : holding(?actor, ?x); success : clear(?y); success : not(on(?x, ?y));",
            "              success : not(clear(?x)); success : not(handempty(?actor)); }",
            "}");
    /** Towers, bottom first. */
    static final int[][] FROM = {{1, 2, 3, 4}, {5, 6, 7}, {8, 9, 10}};
    static final int[][] TO = {{3, 7, 10, 1}, {5, 9, 2}, {4, 8, 6}};

    PlanBench() {
    }

    @Override
    public void run(Report report) throws Exception {
        measure(report, new String[0]);
    }

    /** Runs it alone: {@code [runs]}. */
    public static void main(String[] args) throws Exception {
        measure(new Report(System.out), args);
    }

    static void measure(Report report, String[] args) {
        int runs = args.length > 0 ? Integer.parseInt(args[0]) : 5;
        double[] planning = new double[runs];
        double[] execution = new double[runs];
        double[] length = new double[runs];
        double cold = 0;
        for (int r = -2; r < runs; r++) {
            double[] one = once();
            if (r == -2) {
                cold = one[0];
            }
            if (r >= 0) {
                planning[r] = one[0];
                length[r] = one[1];
                execution[r] = one[2];
            }
        }
        double p = Report.median(planning);
        report.line("plan.blocks10.planning_time", p, "ms");
        report.line("plan.blocks10.plan_length", Report.median(length), "steps");
        report.line("plan.blocks10.execution_time", Report.median(execution), "ms");
        report.line("plan.blocks10.ratio_vs_target_1s", p / 1000.0, "x");
        // the first plan of the JVM: PDDL4J's classes loaded, nothing compiled yet
        report.line("plan.blocks10.first_planning_time", cold, "ms");
    }

    /** One run: planning ms, plan length, execution ms; checks the goal and the final state. */
    private static double[] once() {
        try (GoalManagerImpl gm = GoalManagerImpl.builder().build()) {
            if (!gm.loadScriptText(SCRIPT, "bench-blocks.asl").ok()) {
                throw new IllegalStateException("bench script does not load");
            }
            for (String f : towers(FROM)) {
                gm.getStateMachine().assertFact(f);
            }
            gm.getStateMachine().assertFact("handempty(self)");
            List<String> goal = new ArrayList<>();
            for (int[] t : TO) {
                goal.add("ontable(b" + t[0] + ")");
                for (int i = 1; i < t.length; i++) {
                    goal.add("on(b" + t[i] + ",b" + t[i - 1] + ")");
                }
            }
            long id = gm.submitGoal("and(" + String.join(",", goal) + ")");
            if (gm.joinOnGoal(id, 60_000) != GoalStatus.SUCCEEDED) {
                throw new IllegalStateException("the blocks goal did not succeed: " + gm.getGoal(id)
                        + " " + gm.getGoal(id).getFailCondition());
            }
            for (String f : towers(TO)) {
                if (!gm.getStateMachine().holds(f)) {
                    throw new IllegalStateException("missing after the plan: " + f);
                }
            }
            Goal g = gm.getGoal(id);
            List<GoalPlan> plans = g.getPlans();
            if (plans.size() != 1 || !plans.get(0).found()) {
                throw new IllegalStateException("expected one plan, got " + plans);
            }
            ContextRecord node = g.getContextTree().getChildren().get(0);
            List<ContextRecord> steps = node.getChildren();
            double exec = steps.isEmpty() ? 0
                    : steps.get(steps.size() - 1).getEnded() - steps.get(0).getStarted();
            return new double[] {plans.get(0).planningMillis(), plans.get(0).steps().size(), exec};
        }
    }

    private static List<String> towers(int[][] towers) {
        List<String> out = new ArrayList<>();
        for (int[] t : towers) {
            out.add("ontable(b" + t[0] + ")");
            for (int i = 1; i < t.length; i++) {
                out.add("on(b" + t[i] + ",b" + t[i - 1] + ")");
            }
            out.add("clear(b" + t[t.length - 1] + ")");
        }
        return out;
    }
}
