package io.goalmanager.planner;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.action.ActionConstraints;
import io.goalmanager.asl.LoadResult;
import io.goalmanager.db.ActionEntry;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.state.StateMachine;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;

import static org.assertj.core.api.Assertions.assertThat;

/** The translation to PDDL and the planner on PDDL4J, without the goal layer. */
class Pddl4jPlannerTest {
    private static final Symbol SELF = new Symbol("self");
    private final Pddl4jPlanner planner = new Pddl4jPlanner();
    private final List<GoalManagerImpl> opened = new ArrayList<>();

    @AfterEach
    void closeAll() {
        opened.forEach(GoalManagerImpl::close);
    }

    /** The entries of a script (loaded by a Goal Manager that does not plan). */
    private List<ActionEntry> actions(String asl) {
        GoalManagerImpl gm = GoalManagerImpl.builder().planner(PlannerSettings.none()).build();
        opened.add(gm);
        LoadResult r = gm.loadScriptText(asl, "test.asl");
        assertThat(r.errors()).isEmpty();
        List<ActionEntry> out = new ArrayList<>();
        for (ActionEntry e : gm.getActionDatabase().getEntries()) {
            if (e.getSource().equals("test.asl")) {
                out.add(e);
            }
        }
        return out;
    }

    private List<ActionEntry> blocks() throws Exception {
        return actions(java.nio.file.Files.readString(io.goalmanager.testsupport.PlannerWorlds.BLOCKS));
    }

    private static Set<Term> facts(String... fs) {
        Set<Term> out = new HashSet<>();
        for (String f : fs) {
            out.add(Predicate.parse(f));
        }
        return out;
    }

    private static List<Predicate> goal(String... gs) {
        List<Predicate> out = new ArrayList<>();
        for (String g : gs) {
            out.add(Predicate.parse(g));
        }
        return out;
    }

    private static PlanningProblem problem(List<Predicate> goal, List<ActionEntry> actions, Set<Term> facts) {
        return new PlanningProblem(goal, SELF, actions, facts, null, null, 2_000);
    }

    private static List<String> texts(Plan p) {
        List<String> out = new ArrayList<>();
        for (PlanStep s : p.steps()) {
            out.add(s.text());
        }
        return out;
    }

    static Set<Term> towers(int blocks) {
        // b1..bN stacked in one tower, b1 at the bottom
        Set<Term> f = new HashSet<>();
        f.add(Predicate.parse("ontable(b1)"));
        for (int i = 2; i <= blocks; i++) {
            f.add(Predicate.parse("on(b" + i + ",b" + (i - 1) + ")"));
        }
        f.add(Predicate.parse("clear(b" + blocks + ")"));
        f.add(Predicate.parse("handempty(self)"));
        return f;
    }

    @Test
    void blocksWorldPlanIsFoundAndWorksInTheModel() throws Exception {
        Set<Term> init = facts("ontable(a)", "ontable(b)", "on(c,a)", "clear(c)", "clear(b)", "handempty(self)");
        List<Predicate> g = goal("on(a,b)", "on(b,c)");
        Plan p = planner.plan(problem(g, blocks(), init));
        assertThat(p.outcome()).isEqualTo(Plan.Outcome.FOUND);
        assertThat(texts(p)).containsExactly("unstack(self,c,a)", "putdown(self,c)", "pickup(self,b)",
                "stack(self,b,c)", "pickup(self,a)", "stack(self,a,b)");
        assertThat(Facts.firstFailure(p.steps(), init, g)).isEqualTo(-1);
        assertThat(Facts.apply(init, p.steps())).contains(Predicate.parse("on(a,b)"), Predicate.parse("on(b,c)"));
        PlanStep first = p.steps().get(0);
        assertThat(first.entry().getName()).isEqualTo("unstack");
        assertThat(first.args()).containsExactly(new Symbol("c"), new Symbol("a"));
        assertThat(first.actor()).isEqualTo(SELF);
        assertThat(first.pre()).extracting(Object::toString).containsExactly("on(c,a)", "clear(c)", "handempty(self)");
        assertThat(first.del()).extracting(Object::toString).contains("on(c,a)", "handempty(self)");
        // typed roles: blocks and untyped symbols, as unification takes them
        assertThat(p.domain()).contains(":parameters (?x - (either block untyped) ?y - (either block untyped))");
    }

    @Test
    void aGoalThatHoldsGivesAnEmptyPlan() throws Exception {
        Plan p = planner.plan(problem(goal("ontable(a)"), blocks(), facts("ontable(a)", "clear(a)", "handempty(self)")));
        assertThat(p.outcome()).isEqualTo(Plan.Outcome.FOUND);
        assertThat(p.steps()).isEmpty();
    }

    @Test
    void anUnreachableOneFactGoalIsNoPlan() throws Exception {
        // PDDL4J 3.8.3 answers this one with an empty plan: the check against the model catches it
        Plan p = planner.plan(problem(goal("on(c,c)"), blocks(),
                facts("ontable(a)", "ontable(b)", "on(c,a)", "clear(c)", "clear(b)", "handempty(self)")));
        assertThat(p.outcome()).isEqualTo(Plan.Outcome.NO_PLAN);
        Plan q = planner.plan(problem(goal("painted(a)"), blocks(), facts("ontable(a)")));
        assertThat(q.outcome()).isEqualTo(Plan.Outcome.NO_PLAN);
        assertThat(q.message()).isEqualTo("no action makes painted(a) hold, and it does not hold now");
    }

    @Test
    void existentialAndUniversalGoals() throws Exception {
        Set<Term> init = facts("ontable(a)", "ontable(b)", "clear(a)", "clear(b)", "handempty(self)");
        Plan some = planner.plan(problem(goal("on(?x,b)"), blocks(), init));
        assertThat(texts(some)).containsExactly("pickup(self,a)", "stack(self,a,b)");
        assertThat(some.domain()).contains("(:action gm_reach_goal");
        Plan none = planner.plan(problem(goal("not(holding(self,?x))", "on(a,b)"), blocks(), init));
        assertThat(texts(none)).containsExactly("pickup(self,a)", "stack(self,a,b)");
        Set<Term> holding = facts("holding(self,a)", "ontable(b)", "clear(b)");
        Plan drop = planner.plan(problem(goal("not(holding(self,?x))"), blocks(), holding));
        assertThat(drop.outcome()).isEqualTo(Plan.Outcome.FOUND);
        assertThat(Facts.apply(holding, drop.steps())).noneMatch(f -> f.getName().equals("holding"));
    }

    @Test
    void badStatesRemoveGroundActionsAndBadActionsWholeOnes() throws Exception {
        Set<Term> init = facts("ontable(a)", "ontable(b)", "ontable(c)", "clear(a)", "clear(b)", "clear(c)",
                "handempty(self)");
        ActionConstraints c = new ActionConstraints();
        c.forbidState(Predicate.parse("on(?x,b)"));
        Plan p = planner.plan(new PlanningProblem(goal("on(a,?y)"), SELF, blocks(), init, null, c, 2_000));
        assertThat(texts(p)).containsExactly("pickup(self,a)", "stack(self,a,c)");
        Plan none = planner.plan(new PlanningProblem(goal("on(a,b)"), SELF, blocks(), init, null, c, 2_000));
        assertThat(none.outcome()).isEqualTo(Plan.Outcome.NO_PLAN);
        ActionConstraints noStack = new ActionConstraints();
        noStack.forbidAction("stack");
        Plan q = planner.plan(new PlanningProblem(goal("on(a,c)"), SELF, blocks(), init, null, noStack, 2_000));
        assertThat(q.outcome()).isEqualTo(Plan.Outcome.NO_PLAN);
        assertThat(q.notes()).contains("stack: forbidden (-badaction), left out");
    }

    @Test
    void disjunctiveConditionsGiveOneActionPerChoice() {
        List<ActionEntry> a = actions(String.join("\n",
                "() = enter(Symbol ?room) {",
                "  conditions : {",
                "    or : { pre : hasKey(?actor); pre : open(?room); }",
                "  }",
                "  effects : { success : inside(?actor, ?room); }",
                "}",
                "() = unlock(Symbol ?room) {",
                "  effects : { success : open(?room); }",
                "}"));
        Plan p = planner.plan(problem(goal("inside(self,lab)"), a, facts("room(lab)")));
        assertThat(texts(p)).containsExactly("unlock(self,lab)", "enter(self,lab)");
        // enter_1 needs the key, which nobody has (and no action gives): decided before PDDL4J
        assertThat(p.domain()).contains("(:action enter_2").doesNotContain("(:action enter_1");
        Plan key = planner.plan(problem(goal("inside(self,lab)"), a, facts("hasKey(self)")));
        assertThat(texts(key)).containsExactly("enter(self,lab)");
        assertThat(key.domain()).contains("(:action enter_1").contains("(:action enter_2");
    }

    @Test
    void freeConditionVariablesAreParametersAndFreeDeletesAreUniversal() {
        List<ActionEntry> a = actions(String.join("\n",
                "() = moveTo(Symbol ?to) {",
                "  Symbol !from;",
                "  conditions : { pre : at(!from); pre : road(!from, ?to); }",
                "  effects : { success : at(?to); success : not(at(!from)); }",
                "}",
                "() = dropAll() {",
                "  conditions : { pre : not(broken(?actor, ?any)); }",
                "  effects : { success : not(carrying(?actor, ?what)); success : handsFree(?actor); }",
                "}"));
        Plan p = planner.plan(problem(goal("at(c)", "handsFree(self)"), a,
                facts("at(a)", "road(a,b)", "road(b,c)", "carrying(self,x)", "carrying(self,y)")));
        assertThat(texts(p)).containsExactlyInAnyOrder("moveTo(self,b)", "moveTo(self,c)", "dropAll(self)");
        assertThat(p.domain()).contains(":parameters (?to - object ?from_l - object)")
                .contains("(forall (?what - object) (not (carrying self ?what)))")
                .contains("(forall (?any - object) (not (broken self ?any)))");
        PlanStep drop = p.steps().stream().filter(s -> s.entry().getName().equals("dropAll")).findFirst().orElseThrow();
        assertThat(drop.args()).isEmpty();
        assertThat(drop.del()).extracting(Object::toString).containsExactly("carrying(self,?what)");
    }

    @Test
    void rulesAnswerForPredicatesNoActionChangesAndWhatCannotBeListedIsNoted() {
        List<ActionEntry> a = actions(String.join("\n",
                "() = go(Symbol ?to) {",
                "  Symbol !from;",
                "  conditions : { pre : at(?actor, !from); pre : linked(!from, ?to); pre : sensorOk(?to); }",
                "  effects : { success : at(?actor, ?to); success : not(at(?actor, !from)); }",
                "}"));
        StateMachine sm = new StateMachine();
        try {
            sm.getBelief().loadTheory("link(a,b). linked(X,Y) :- link(X,Y). linked(X,Y) :- link(Y,X).", "t.pl");
            sm.assertFact("at(self,b)");
            // a predicate the belief cannot list (a builtin that wants its arguments bound, say)
            java.util.function.Function<Term, List<java.util.Map<io.goalmanager.fol.Variable, Symbol>>> query = q -> {
                if (q.getName().equals("sensorOk")) {
                    throw new IllegalStateException("instantiation error");
                }
                return sm.query(q);
            };
            Plan p = planner.plan(new PlanningProblem(goal("at(self,a)"), SELF, a, facts("at(self,b)"), query,
                    null, 2_000));
            assertThat(texts(p)).containsExactly("go(self,a)");
            assertThat(p.statics()).contains(Predicate.parse("linked(b,a)"), Predicate.parse("linked(a,b)"));
            assertThat(p.problem()).contains("(linked b a)");
            assertThat(p.notes()).containsExactly("sensorOk/1: the belief cannot list it (instantiation error);"
                    + " conditions on it are assumed to hold and checked when the step runs");
            assertThat(p.domain()).doesNotContain("sensorok");
        } finally {
            sm.close();
        }
    }

    @Test
    void groundConditionsOnPredicatesNoActionChangesAreDecidedBeforehand() {
        // PDDL4J 3.8.3 would drop enter_1 although hasKey(self) holds
        List<ActionEntry> a = actions(String.join("\n",
                "() = enter(Symbol ?room) {",
                "  conditions : { pre : hasKey(?actor); }",
                "  effects : { success : inside(?actor, ?room); }",
                "}",
                "() = fly(Symbol ?room) {",
                "  conditions : { pre : hasWings(?actor); }",
                "  effects : { success : inside(?actor, ?room); }",
                "}"));
        Plan p = planner.plan(problem(goal("inside(self,lab)"), a, facts("hasKey(self)")));
        assertThat(texts(p)).containsExactly("enter(self,lab)");
        assertThat(p.domain()).contains(":precondition (and)").doesNotContain("(:action fly");
    }

    @Test
    void typesNumbersCompoundsAndNamesPddlCannotTake() {
        List<ActionEntry> a = actions(String.join("\n",
                "() = weigh(Symbol ?thing:box, int ?kg) {",
                "  Symbol !room;",
                "  conditions : { pre : scale(?kg); pre : at(?thing:box, !room); }",
                "  effects : { success : weighed(?thing, ?kg); }",
                "}",
                "() = keep(java.util.List ?things) {",
                "  effects : { success : kept(?things); }",
                "}",
                "() = paint(Symbol ?x) {",
                "  effects : { success : colour(?x, rgb(?x)); }",
                "}"));
        Set<Term> init = facts("scale(5)", "scale(heavy)", "at(crate,kitchen)");
        // FOL is case-sensitive, PDDL is not: Kitchen and kitchen stay two objects
        init.add(new Predicate("at", new Symbol("crate"), new Symbol("Kitchen")));
        Plan p = planner.plan(problem(goal("weighed(crate:box,5)"), a, init));
        assertThat(texts(p)).containsExactly("weigh(self,crate:box,5)");
        assertThat(p.steps().get(0).args()).containsExactly(new Symbol("crate", "box"), new Symbol("5"));
        assertThat(p.domain()).contains("?kg - gm_number").contains("(:types untyped box - object gm_number - untyped)")
                .contains("crate - box").contains("n5 - gm_number").contains("(gm_at ?a0 ?a1)");
        assertThat(p.problem()).contains("kitchen - untyped").contains("kitchen_2 - untyped").contains("heavy - untyped");
        assertThat(p.notes()).contains("keep: input ?things is a java.util.List, which no fact can give; left out",
                "paint: effect colour(?x,rgb(?x)) cannot be written in PDDL; left out");
    }

    @Test
    void groundCompoundArgumentsAreObjects() {
        List<ActionEntry> a = actions(String.join("\n",
                "() = grab(Symbol ?thing) {",
                "  conditions : { pre : on(?thing, table); }",
                "  effects : { success : holding(?actor, ?thing); success : not(on(?thing, table)); }",
                "}"));
        Plan p = planner.plan(problem(goal("holding(self,cup(red))"), a, facts("on(cup(red),table)")));
        assertThat(texts(p)).containsExactly("grab(self,cup(red))");
        assertThat(p.steps().get(0).args().get(0)).isInstanceOf(Term.class);
    }

    @Test
    void aTightTimeBoundEndsInTimeout() throws Exception {
        Set<Term> init = towers(10);
        List<Predicate> g = new ArrayList<>();
        g.add(Predicate.parse("ontable(b10)"));
        for (int i = 9; i >= 1; i--) {
            g.add(Predicate.parse("on(b" + i + ",b" + (i + 1) + ")"));
        }
        Plan p = planner.plan(new PlanningProblem(g, SELF, blocks(), init, null, null, 1));
        assertThat(p.outcome()).isEqualTo(Plan.Outcome.TIMEOUT);
    }
}
