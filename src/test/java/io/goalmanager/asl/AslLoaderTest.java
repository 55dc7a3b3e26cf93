package io.goalmanager.asl;

import io.goalmanager.action.ActionStatus;
import io.goalmanager.annotations.ConditionType;
import io.goalmanager.annotations.EffectType;
import io.goalmanager.asl.ast.ActionDefinition;
import io.goalmanager.asl.ast.CallKind;
import io.goalmanager.asl.ast.ConditionAtom;
import io.goalmanager.asl.ast.ConditionClause;
import io.goalmanager.asl.ast.EffectSpec;
import io.goalmanager.asl.ast.Expr;
import io.goalmanager.asl.ast.InterruptHook;
import io.goalmanager.asl.ast.Observability;
import io.goalmanager.asl.ast.Pos;
import io.goalmanager.asl.ast.RecoveryField;
import io.goalmanager.asl.ast.Role;
import io.goalmanager.asl.ast.Stmt;
import io.goalmanager.asl.ast.TypeRef;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;
import io.goalmanager.goal.GoalStatus;
import org.junit.jupiter.api.Nested;
import org.junit.jupiter.api.Test;

import java.nio.file.Path;
import java.util.List;
import java.util.Map;

import static io.goalmanager.asl.AslTestSupport.RESOURCES;
import static io.goalmanager.asl.AslTestSupport.body;
import static io.goalmanager.asl.AslTestSupport.loadOk;
import static io.goalmanager.asl.AslTestSupport.single;
import static org.assertj.core.api.Assertions.assertThat;

/** AslLoader: each construct of the grammar becomes the definition it means. */
class AslLoaderTest {

    /** Positions never take part in equality; expected records use this one. */
    private static final Pos P = Pos.NONE;

    private static TypeRef type(Class<?> c) {
        return new TypeRef(c, c.getName());
    }

    private static Expr.Literal sym(String name) {
        return new Expr.Literal(new Symbol(name));
    }

    private static Expr.Var var(String name) {
        return new Expr.Var(name);
    }

    private static Expr.Call call(CallKind kind, String name, Expr... args) {
        return new Expr.Call(kind, null, name, List.of(args), P);
    }

    private static Predicate pred(String text) {
        return Predicate.parse(text);
    }

    private static Expr only(String body) {
        List<Stmt> s = body(body);
        assertThat(s).hasSize(1);
        return ((Stmt.Eval) s.get(0)).expr();
    }

    @Nested
    class Signature {
        @Test
        void rolesHaveTypesDefaultsSemanticTypesAndBareNames() {
            ActionDefinition d = single("(java.lang.String ?r = \"def\", Symbol out2) = move[\"moves ?x\"]"
                    + "(Symbol ?x, int ?n = 3, Symbol ?obj:physobj, java.lang.Double ?speed = 0.5, Symbol bare) { }");
            assertThat(d.name()).isEqualTo("move");
            assertThat(d.description()).isEqualTo("moves ?x");
            assertThat(d.returns()).containsExactly(
                    new Role("?r", type(String.class), null, new Expr.Text("def")),
                    new Role("?out2", type(Symbol.class), null, null));
            assertThat(d.inputs()).containsExactly(
                    new Role("?x", type(Symbol.class), null, null),
                    new Role("?n", type(int.class), null, new Expr.Literal(3)),
                    new Role("?obj", type(Symbol.class), "physobj", null),
                    new Role("?speed", type(Double.class), null, new Expr.Literal(0.5)),
                    new Role("?bare", type(Symbol.class), null, null));
            assertThat(d.signature()).isEqualTo("move(?actor,?x,?n,?obj,?speed,?bare)");
        }

        @Test
        void roleDefaultsMayBePredicatesNamesAndStrings() {
            ActionDefinition d = single("() = c(Predicate ?g = goal(mostRecent), Symbol ?arm = arm, Symbol ?a2 = \"arm\", "
                    + "Symbol ?t = cup:physobj) { }");
            assertThat(d.inputs()).extracting(Role::defaultValue).containsExactly(
                    new Expr.TermValue(pred("goal(mostRecent)")), sym("arm"), new Expr.Text("arm"),
                    new Expr.Literal(new Symbol("cup", "physobj")));
        }

        @Test
        void actorIsImplicitAndMayBeWrittenOutAsTheFirstRole() {
            ActionDefinition plain = single("() = go(Symbol ?to) { }");
            assertThat(plain.signature()).isEqualTo("go(?actor,?to)");
            assertThat(single("() = go(Symbol ?actor, Symbol ?to) { }")).isEqualTo(plain);
            assertThat(single("() = go(Symbol ?actor:mover, Symbol ?to) { }").inputs()).extracting(Role::name)
                    .containsExactly("?to");
            // ?actor is readable in the body without any declaration
            assertThat(loadOk("() = who() { op:log(\"info\", ?actor); }")).hasSize(1);
        }

        @Test
        void descriptionEscapesAreResolvedAndAnEmptyOneIsKept() {
            assertThat(single("() = d[\"say \\\"hi\\\" \\\\ now\"]() { }").description()).isEqualTo("say \"hi\" \\ now");
            assertThat(single("() = d[\"\"]() { }").description()).isEmpty();
            assertThat(single("() = d() { }").description()).isNull();
        }

        @Test
        void keywordsCanBeActionAndPredicateNames() {
            ActionDefinition d = single("() = goal(Symbol ?x) { effects : { success : state(?x, if, for); } }");
            assertThat(d.name()).isEqualTo("goal");
            assertThat(d.effects().get(0).predicate()).isEqualTo(pred("state(?x,if,for)"));
        }
    }

    @Nested
    class Settings {
        @Test
        void everySettingIsReadAndUnwrittenOnesAreNull() {
            ActionDefinition d = single("() = s() { benefit = 4.0; cost = 3; minurg = 0.6; maxurg = 0.7; timeout = 2500; }");
            assertThat(List.of(d.benefit(), d.cost(), d.minUrgency(), d.maxUrgency())).containsExactly(4.0, 3.0, 0.6, 0.7);
            assertThat(d.timeout()).isEqualTo(2500L);
            ActionDefinition none = single("() = s() { }");
            assertThat(none.benefit()).isNull();
            assertThat(none.timeout()).isNull();
            assertThat(none.benefitOrDefault()).isZero();
            assertThat(none.timeoutOrDefault()).isZero();
        }
    }

    @Nested
    class ConditionsAndEffects {
        @Test
        void conditionsAreClausesInConjunctiveNormalForm() {
            ActionDefinition d = single("() = c(Symbol ?x) {\n conditions : {\n"
                    + "  pre : a(?x);\n"
                    + "  or : { pre true : b(); pre false : c(); pre obs : d(); pre infer : e(); pre : f(); }\n"
                    + "  overall : g();\n"
                    + "  or : { overall obs : g1(); overall : g2(); }\n"
                    + "  obligation : h(?actor);\n"
                    + "  pre : ~i(?x);\n"
                    + "  pre : not(j(?x));\n"
                    + " }\n}");
            assertThat(d.conditions()).containsExactly(
                    new ConditionClause(ConditionType.PRE, List.of(new ConditionAtom(pred("a(?x)"), Observability.DEFAULT))),
                    new ConditionClause(ConditionType.PRE, List.of(
                            new ConditionAtom(pred("b()"), Observability.OBSERVE),
                            new ConditionAtom(pred("c()"), Observability.INFER),
                            new ConditionAtom(pred("d()"), Observability.OBSERVE),
                            new ConditionAtom(pred("e()"), Observability.INFER),
                            new ConditionAtom(pred("f()"), Observability.DEFAULT))),
                    new ConditionClause(ConditionType.OVERALL, List.of(new ConditionAtom(pred("g()"), Observability.DEFAULT))),
                    new ConditionClause(ConditionType.OVERALL, List.of(
                            new ConditionAtom(pred("g1()"), Observability.OBSERVE),
                            new ConditionAtom(pred("g2()"), Observability.DEFAULT))),
                    new ConditionClause(ConditionType.OBLIGATION, List.of(new ConditionAtom(pred("h(?actor)"), Observability.DEFAULT))),
                    new ConditionClause(ConditionType.PRE, List.of(new ConditionAtom(pred("not(i(?x))"), Observability.DEFAULT))),
                    new ConditionClause(ConditionType.PRE, List.of(new ConditionAtom(pred("not(j(?x))"), Observability.DEFAULT))));
            assertThat(d.conditions(ConditionType.PRE)).hasSize(4);
            assertThat(d.conditions(ConditionType.OBLIGATION)).hasSize(1);
        }

        @Test
        void aBareNameIsANullaryPredicateAndArgumentsFollowTheirOwnRules() {
            Predicate p = single("() = c(Symbol ?x) { conditions : { pre : ready; pre : at(?x, X, _, \"Kitchen\", 3l, 2.5f, "
                    + "cup:physobj, ?x:physobj, java.lang.Integer, not(p()), ~q(r)); } }").conditions().get(1).options().get(0).predicate();
            assertThat(single("() = c() { conditions : { pre : ready; } }").conditions().get(0).options().get(0).predicate())
                    .isEqualTo(new Predicate("ready"));
            assertThat(p.getArgs()).containsExactly(new Variable("?x"), new Variable("X"), new Variable("_"),
                    new Symbol("Kitchen"), new Symbol("3"), new Symbol("2.5"), new Symbol("cup", "physobj"),
                    new Variable("?x", "physobj"), new Symbol("java.lang.Integer"),
                    new Term("not", new Predicate("p")), new Term("not", new Predicate("q", new Symbol("r"))));
        }

        @Test
        void effectsOfEveryTypeWithTheirFlags() {
            ActionDefinition d = single("() = e(Symbol ?o) { effects : {\n"
                    + " always : started(?actor);\n always false : side(?o);\n success : done(?o);\n success true : moved(?o);\n"
                    + " success obs : placed(?o);\n success infer : believed(?o);\n failure : failed(?o);\n nonperf : skipped(?o);\n"
                    + " success : ~on(?o, table);\n} }");
            assertThat(d.effects()).containsExactly(
                    new EffectSpec(EffectType.ALWAYS, pred("started(?actor)"), Observability.DEFAULT, false),
                    new EffectSpec(EffectType.ALWAYS, pred("side(?o)"), Observability.INFER, false),
                    new EffectSpec(EffectType.SUCCESS, pred("done(?o)"), Observability.DEFAULT, false),
                    new EffectSpec(EffectType.SUCCESS, pred("moved(?o)"), Observability.OBSERVE, false),
                    new EffectSpec(EffectType.SUCCESS, pred("placed(?o)"), Observability.OBSERVE, false),
                    new EffectSpec(EffectType.SUCCESS, pred("believed(?o)"), Observability.INFER, false),
                    new EffectSpec(EffectType.FAILURE, pred("failed(?o)"), Observability.DEFAULT, false),
                    new EffectSpec(EffectType.NONPERF, pred("skipped(?o)"), Observability.DEFAULT, false),
                    new EffectSpec(EffectType.SUCCESS, pred("not(on(?o,table))"), Observability.DEFAULT, false));
            assertThat(d.effects(EffectType.SUCCESS)).hasSize(5);
        }

        @Test
        void locksAndObservesCollectInOrder() {
            ActionDefinition d = single("() = l(Term ?t) { locks : motionLock, armLock; locks : headLock;\n"
                    + " observes : on(?x, table), under(?x, table); observes : near(?x); }");
            assertThat(d.locks()).containsExactly("motionLock", "armLock", "headLock");
            assertThat(d.observes()).containsExactly(pred("on(?x,table)"), pred("under(?x,table)"), pred("near(?x)"));
        }

        @Test
        void onInterruptHooksIncludingResumeReset() {
            ActionDefinition d = single("() = h() { onInterrupt : {\n cancel : act:stopMoving();\n"
                    + " suspend : tsc:pause(1, \"slow\");\n resume : reset;\n} }");
            assertThat(d.hooks()).containsExactly(
                    new InterruptHook(InterruptHook.Kind.CANCEL, call(CallKind.ACT, "stopMoving"), false),
                    new InterruptHook(InterruptHook.Kind.SUSPEND,
                            call(CallKind.TSC, "pause", new Expr.Literal(1), new Expr.Text("slow")), false),
                    new InterruptHook(InterruptHook.Kind.RESUME, null, true));
            InterruptHook resume = single("() = h() { onInterrupt : { resume : ?actor.goal:at(?actor, home); } }").hooks().get(0);
            assertThat(resume.call().kind()).isEqualTo(CallKind.GOAL);
            assertThat(resume.call().actor()).isEqualTo(var("?actor"));
        }

        @Test
        void recoveryFieldsAreKept() {
            ActionDefinition d = single("() = r() { recovery : {\n failureReasons : {grasping(X, Y)}\n"
                    + " actionStatuses : {FAIL_PRECONDITIONS, FAIL_POSTCONDITIONS};\n goals : {}\n} }");
            assertThat(d.recovery()).containsExactly(
                    new RecoveryField("failureReasons", List.of(new Expr.TermValue(pred("grasping(X,Y)")))),
                    new RecoveryField("actionStatuses", List.of(sym("FAIL_PRECONDITIONS"), sym("FAIL_POSTCONDITIONS"))),
                    new RecoveryField("goals", List.of()));
        }
    }

    @Nested
    class Declarations {
        @Test
        void withAndWithoutInitialiser() {
            List<Stmt> s = body("java.lang.Integer !i;\n java.lang.String !s = \"x\";\n Symbol !c = op:newObject(\"java.lang.String\", \"y\");\n"
                    + " java.lang.Long !id = async { op:sleep(1); };\n ActionStatus !st = join(!id);\n Symbol ?g = \"s\";\n"
                    + " Symbol !typed:physobj;\n Symbol !a = act:pick(?actor);");
            assertThat(s).containsExactly(
                    new Stmt.Declare(type(Integer.class), "!i", null, P),
                    new Stmt.Declare(type(String.class), "!s", new Expr.Text("x"), P),
                    new Stmt.Declare(type(Symbol.class), "!c",
                            call(CallKind.OP, "newObject", new Expr.Text("java.lang.String"), new Expr.Text("y")), P),
                    new Stmt.Declare(type(Long.class), "!id", new Expr.Async(new io.goalmanager.asl.ast.Block(
                            List.of(new Stmt.Eval(call(CallKind.OP, "sleep", new Expr.Literal(1)), P))), P), P),
                    new Stmt.Declare(type(ActionStatus.class), "!st", new Expr.Join(var("!id"), null, P), P),
                    new Stmt.Declare(type(Symbol.class), "?g", new Expr.Text("s"), P),
                    new Stmt.Declare(type(Symbol.class), "!typed", null, P),
                    new Stmt.Declare(type(Symbol.class), "!a", call(CallKind.ACT, "pick", var("?actor")), P));
        }

        @Test
        void typesResolveThroughImportsAliasesPrimitivesArraysAndDiarcPackages() {
            ActionDefinition d = single("import java.util.List;\nimport java.lang.String as MyStr;\n"
                    + "() = t() {\n List !l; MyStr !s; int !i; double[] !ds; java.util.Map<java.lang.String, List> !m;\n"
                    + " edu.tufts.hrilab.fol.Symbol !a; edu.tufts.hrilab.fol.Predicate !b; com.fol.Variable !c;\n"
                    + " com.action.ActionStatus !d; edu.tufts.hrilab.action.ActionStatus !e; edu.tufts.hrilab.action.goal.GoalStatus !f;\n"
                    + " Symbol !g; Variable !h; Term !j; Predicate !k; ActionStatus !n; String !o; java.util.Map.Entry !p;\n}");
            assertThat(d.body().statements()).<Object>extracting(st -> ((Stmt.Declare) st).type().type()).containsExactly(
                    List.class, String.class, int.class, double[].class, Map.class,
                    Symbol.class, Predicate.class, Variable.class,
                    ActionStatus.class, ActionStatus.class, GoalStatus.class,
                    Symbol.class, Variable.class, Term.class, Predicate.class, ActionStatus.class, String.class,
                    Map.Entry.class);
            assertThat(((Stmt.Declare) d.body().statements().get(1)).type().written()).isEqualTo("MyStr");
        }
    }

    @Nested
    class Statements {
        @Test
        void assignmentsWithOneOrSeveralTargets() {
            assertThat(body("!x = 5;\n !y = !x;\n (!a, !b) = act:two();\n (!c) = act:one();\n ?r = op:+(1, 2);\n !p = on(a, ?r);"))
                    .containsExactly(
                            new Stmt.Assign(List.of("!x"), new Expr.Literal(5), P),
                            new Stmt.Assign(List.of("!y"), var("!x"), P),
                            new Stmt.Assign(List.of("!a", "!b"), call(CallKind.ACT, "two"), P),
                            new Stmt.Assign(List.of("!c"), call(CallKind.ACT, "one"), P),
                            new Stmt.Assign(List.of("?r"), call(CallKind.OP, "+", new Expr.Literal(1), new Expr.Literal(2)), P),
                            new Stmt.Assign(List.of("!p"), new Expr.TermValue(pred("on(a,?r)")), P));
        }

        @Test
        void ifElseifElse() {
            Stmt.If f = (Stmt.If) body("if (true) { op:a(); } elseif (false) { op:b(); } elseif (op:c()) { } else { op:d(); }").get(0);
            assertThat(f.branches()).extracting(Stmt.Branch::condition)
                    .containsExactly(new Expr.Literal(true), new Expr.Literal(false), call(CallKind.OP, "c"));
            assertThat(f.branches().get(0).body().statements()).containsExactly(new Stmt.Eval(call(CallKind.OP, "a"), P));
            assertThat(f.branches().get(2).body().isEmpty()).isTrue();
            assertThat(f.otherwise().statements()).containsExactly(new Stmt.Eval(call(CallKind.OP, "d"), P));
            assertThat(((Stmt.If) body("if (true) { }").get(0)).otherwise().isEmpty()).isTrue();
        }

        @Test
        void whileAndDoWhile() {
            List<Stmt> s = body("while (op:lt(1, 2)) { op:a(); }\n do { op:b(); } while (~op:c());");
            assertThat(((Stmt.While) s.get(0)).doWhile()).isFalse();
            assertThat(((Stmt.While) s.get(0)).condition()).isEqualTo(call(CallKind.OP, "lt", new Expr.Literal(1), new Expr.Literal(2)));
            assertThat(((Stmt.While) s.get(1)).doWhile()).isTrue();
            assertThat(((Stmt.While) s.get(1)).condition()).isEqualTo(new Expr.Not(call(CallKind.OP, "c")));
        }

        @Test
        void forWithEveryUpdateForm() {
            List<Stmt> s = body("for (!i = 0; !i lt 10; !i++) { }\n for (!i = 9; !i gt 0; !i--) { }\n"
                    + " for (!i = 0; !i lt 10; !i += 2) { }\n for (!i = 9; !i gt 0; !i -= 3) { }\n"
                    + " for (!i = 1; !i lt 99; !i *= 2) { }\n for (!i = 64; !i gt 1; !i /= 2) { }\n"
                    + " for (!i = 0; !i lt 5; !i = op:+(!i, 1)) { }\n for (!i; !i lt 3; !i++) { }");
            assertThat(s).extracting(st -> ((Stmt.For) st).update()).containsExactly("++", "--", "+=", "-=", "*=", "/=", "=", "++");
            assertThat(s).extracting(st -> ((Stmt.For) st).step()).containsExactly(null, null, new Expr.Literal(2),
                    new Expr.Literal(3), new Expr.Literal(2), new Expr.Literal(2),
                    call(CallKind.OP, "+", var("!i"), new Expr.Literal(1)), null);
            Stmt.For first = (Stmt.For) s.get(0);
            assertThat(first.variable()).isEqualTo("!i");
            assertThat(first.init()).isEqualTo(new Expr.Literal(0));
            assertThat(first.bound()).isEqualTo(new Expr.Literal(10));
            assertThat(((Stmt.For) s.get(7)).init()).isNull();
        }

        @Test
        void forComparisonNamesAndAliasesAreNormalised() {
            String[][] cases = {{"lt", "lt"}, {"<", "lt"}, {"le", "le"}, {"leq", "le"}, {"<=", "le"}, {"gt", "gt"},
                    {">", "gt"}, {"ge", "ge"}, {"geq", "ge"}, {">=", "ge"}, {"==", "=="}, {"!=", "!="}};
            for (String[] c : cases) {
                Stmt.For f = (Stmt.For) body("for (!i = 0; !i " + c[0] + " 3; !i++) { }").get(0);
                assertThat(f.comparison()).as(c[0]).isEqualTo(c[1]);
            }
        }

        @Test
        void foreachOverACollection() {
            Stmt.Foreach f = (Stmt.Foreach) body("java.util.List !l; foreach (!x : !l) { op:log(\"info\", !x); }").get(1);
            assertThat(f.variable()).isEqualTo("!x");
            assertThat(f.collection()).isEqualTo(var("!l"));
            assertThat(f.body().statements()).hasSize(1);
        }

        @Test
        void tryWithEveryCatchFormAndFinally() {
            Stmt.Try t = (Stmt.Try) body("try { act:a(); } catch (FAIL_PRECONDITIONS, !e) { } catch (CANCEL) { } "
                    + "catch (!f) { } catch () { } finally { op:b(); }").get(0);
            assertThat(t.body().statements()).containsExactly(new Stmt.Eval(call(CallKind.ACT, "a"), P));
            assertThat(t.catches()).extracting(Stmt.Catch::status).containsExactly("FAIL_PRECONDITIONS", "CANCEL", null, null);
            assertThat(t.catches()).extracting(Stmt.Catch::variable).containsExactly("!e", null, "!f", null);
            assertThat(t.finallyBlock().statements()).hasSize(1);
            assertThat(((Stmt.Try) body("try { } catch () { }").get(0)).finallyBlock()).isNull();
        }

        @Test
        void exitWithNoneOneOrTwoArgumentsAndReturn() {
            List<Stmt> s = body("exit;\n exit();\n exit(FAIL_PRECONDITIONS);\n exit(FAIL, not(walked(?actor)));\n"
                    + " ActionStatus !s; exit(!s, !s);\n return;");
            assertThat(s).containsExactly(new Stmt.Exit(null, null, P), new Stmt.Exit(null, null, P),
                    new Stmt.Exit(sym("FAIL_PRECONDITIONS"), null, P),
                    new Stmt.Exit(sym("FAIL"), new Expr.TermValue(pred("not(walked(?actor))")), P),
                    new Stmt.Declare(type(ActionStatus.class), "!s", null, P),
                    new Stmt.Exit(var("!s"), var("!s"), P), new Stmt.Return(P));
        }

        @Test
        void asyncAndJoinWithAndWithoutTargetsAndTimeouts() {
            List<Stmt> s = body("!id = async { op:sleep(5); }\n async { op:sleep(1); }\n join(!id);\n !st = join(!id, 100);");
            assertThat(s.get(0)).isEqualTo(new Stmt.Assign(List.of("!id"), new Expr.Async(new io.goalmanager.asl.ast.Block(
                    List.of(new Stmt.Eval(call(CallKind.OP, "sleep", new Expr.Literal(5)), P))), P), P));
            assertThat(s.get(1)).isInstanceOfSatisfying(Stmt.Eval.class, e -> assertThat(e.expr()).isInstanceOf(Expr.Async.class));
            assertThat(s.get(2)).isEqualTo(new Stmt.Eval(new Expr.Join(var("!id"), null, P), P));
            assertThat(s.get(3)).isEqualTo(new Stmt.Assign(List.of("!st"), new Expr.Join(var("!id"), new Expr.Literal(100), P), P));
        }

        @Test
        void booleanConditionsNestWithPrecedence() {
            Stmt.If f = (Stmt.If) body("java.lang.Boolean !flag = true;\n"
                    + " if (op:a() && op:b() || ~op:c() && true || false || (!flag)) { }").get(1);
            assertThat(f.branches().get(0).condition()).isEqualTo(new Expr.Or(List.of(
                    new Expr.And(List.of(call(CallKind.OP, "a"), call(CallKind.OP, "b"))),
                    new Expr.And(List.of(new Expr.Not(call(CallKind.OP, "c")), new Expr.Literal(true))),
                    new Expr.Literal(false), var("!flag"))));
        }

        @Test
        void statementPositionsAreLineAndColumn() {
            ActionDefinition d = single("() = p() {\n  op:sleep(1);\n    if (true) {\n      act:x();\n    }\n}");
            assertThat(d.pos()).isEqualTo(new Pos(1, 1));
            assertThat(d.pos().line()).isEqualTo(1);
            Stmt first = d.body().statements().get(0);
            assertThat(List.of(first.pos().line(), first.pos().column())).containsExactly(2, 3);
            Stmt.If f = (Stmt.If) d.body().statements().get(1);
            assertThat(List.of(f.pos().line(), f.pos().column())).containsExactly(3, 5);
            Expr.Call x = (Expr.Call) ((Stmt.Eval) f.branches().get(0).body().statements().get(0)).expr();
            assertThat(List.of(x.pos().line(), x.pos().column())).containsExactly(4, 7);
        }
    }

    @Nested
    class Calls {
        @Test
        void everyCallKind() {
            List<Stmt> s = body("act:a(); op:log(\"info\", \"x\"); tsc:t(1); goal:at(?actor, home); state:at(?actor, hall); "
                    + "obs:on(!x, table); act:noParens;");
            assertThat(s).extracting(st -> ((Expr.Call) ((Stmt.Eval) st).expr()).kind()).containsExactly(
                    CallKind.ACT, CallKind.OP, CallKind.TSC, CallKind.GOAL, CallKind.GOAL, CallKind.OBS, CallKind.ACT);
            assertThat(((Expr.Call) ((Stmt.Eval) s.get(6)).expr()).args()).isEmpty();
        }

        @Test
        void actorPrefixesOnEveryKindButOp() {
            List<Stmt> s = body("Symbol !r = robot2;\n ?actor.act:a(); !r.act:a(); robot1.act:a(); \"robot two\".act:a();"
                    + " ?actor.goal:at(?actor, home); !r.obs:on(!y, table); robot1.tsc:t();");
            assertThat(s.subList(1, s.size())).extracting(st -> ((Expr.Call) ((Stmt.Eval) st).expr()).actor()).containsExactly(
                    var("?actor"), var("!r"), sym("robot1"), new Expr.Text("robot two"), var("?actor"), var("!r"), sym("robot1"));
            assertThat(((Expr.Call) ((Stmt.Eval) s.get(1)).expr()).kind()).isEqualTo(CallKind.ACT);
        }

        @Test
        void operatorSymbolsAreCallNames() {
            String[] ops = {"+", "-", "*", "/", "%", "++", "--", "==", "!=", "!", "||", "&&", "gt", "ge", "lt", "le", "geq", "leq"};
            for (String op : ops) {
                assertThat(((Expr.Call) only("op:" + op + "(1, 2);")).name()).as(op).isEqualTo(op);
            }
        }

        @Test
        void argumentsOfEveryValueKind() {
            Expr.Call c = (Expr.Call) only("act:f(1, -2, 3l, 4.5, 5f, 6d, 1e3, \"s\", true, false, mug, cup:physobj, "
                    + "java.lang.Integer, on(a, ?actor), ~p(x), ?actor, none());");
            assertThat(c.args()).containsExactly(new Expr.Literal(1), new Expr.Literal(-2), new Expr.Literal(3L),
                    new Expr.Literal(4.5), new Expr.Literal(5f), new Expr.Literal(6.0), new Expr.Literal(1000.0),
                    new Expr.Text("s"), new Expr.Literal(true), new Expr.Literal(false), sym("mug"),
                    new Expr.Literal(new Symbol("cup", "physobj")), sym("java.lang.Integer"),
                    new Expr.TermValue(pred("on(a,?actor)")), new Expr.TermValue(pred("not(p(x))")), var("?actor"),
                    new Expr.TermValue(new Predicate("none")));
        }

        @Test
        void numberSuffixesChooseTheJavaType() {
            Expr.Call c = (Expr.Call) only("op:f(7, 7l, 7L, 7f, 7F, 7d, 7D, 7.0, 2147483648, .5, -0.25e-2);");
            assertThat(c.args()).extracting(a -> ((Expr.Literal) a).value()).containsExactly(
                    7, 7L, 7L, 7f, 7f, 7.0, 7.0, 7.0, 2147483648L, 0.5, -0.0025);
        }

        @Test
        void aGoalOrObservationHeldInAVariable() {
            List<Stmt> s = body("Predicate !p = at(?actor, home);\n goal:!p;\n ?actor.obs:!p;");
            assertThat(((Stmt.Eval) s.get(1)).expr()).isEqualTo(call(CallKind.GOAL, "!p"));
            Expr.Call obs = (Expr.Call) ((Stmt.Eval) s.get(2)).expr();
            assertThat(obs.name()).isEqualTo("!p");
            assertThat(obs.actor()).isEqualTo(var("?actor"));
        }

        @Test
        void freeVariablesOfGoalAndObservationArgumentsNeedNoDeclaration() {
            assertThat(body("goal:at(?actor, !where); op:log(\"info\", !where); obs:on(!thing, table);")).hasSize(3);
        }
    }

    @Nested
    class Lexical {
        @Test
        void commentsAreWhitespaceEverywhere() {
            ActionDefinition d = single("// leading\n/* block\n comment */ () = /* inside */ c() { // trailing\n"
                    + " op:/* between */log(\"info\", /* arg */ \"x\"); /** doc */\n} // end");
            assertThat(d.body().statements()).containsExactly(
                    new Stmt.Eval(call(CallKind.OP, "log", new Expr.Text("info"), new Expr.Text("x")), P));
        }

        @Test
        void stringEscapesAreKeptInTextAndResolvedInPredicates() {
            ActionDefinition d = single("() = s() { conditions : { pre : said(\"a\\\"b\\\\c\"); }\n"
                    + " op:log(\"info\", \"q\\\" \\\\ \\?x \\!y\"); }");
            assertThat(d.conditions().get(0).options().get(0).predicate().getArgs()).containsExactly(new Symbol("a\"b\\c"));
            assertThat(((Expr.Call) ((Stmt.Eval) d.body().statements().get(0)).expr()).args().get(1))
                    .isEqualTo(new Expr.Text("q\\\" \\\\ \\?x \\!y"));
        }

        @Test
        void whitespaceIsFreeBetweenTokens() {
            assertThat(single("()=a(){op: log (\"info\",\">> x\");if(true){op:sleep(1);}else{op:sleep(2);}}"))
                    .isEqualTo(single("() = a() {\n  op:log(\"info\", \">> x\");\n  if (true) { op:sleep(1); } else { op:sleep(2); }\n}"));
        }
    }

    @Nested
    class Files {
        @Test
        void theConstructsScriptLoadsCompletely() {
            LoadResult r = new AslLoader().load(RESOURCES.resolve("constructs.asl"));
            assertThat(r.errors()).isEmpty();
            assertThat(r.definitions()).extracting(ActionDefinition::name)
                    .containsExactly("template", "observer", "interrupts", "resumer", "statements");
            ActionDefinition template = r.definitions().get(0);
            assertThat(template.description()).isEqualTo("a template with \"quotes\"");
            assertThat(template.locks()).containsExactly("motionLock", "armLock");
        }

        @Test
        void overloadsByArityAreDistinctActions() {
            assertThat(loadOk("() = go() { }\n() = go(Symbol ?to) { }\n() = go(Symbol ?from, Symbol ?to) { }")).hasSize(3);
        }

        @Test
        void aFileNamesItsProblems() {
            LoadResult r = new AslLoader().load(Path.of("no", "such", "file.asl"));
            assertThat(r.definitions()).isEmpty();
            assertThat(r.problems()).extracting(AslProblem::toString)
                    .containsExactly(Path.of("no", "such", "file.asl") + ":1:1: cannot read file: no such file");
        }
    }
}
