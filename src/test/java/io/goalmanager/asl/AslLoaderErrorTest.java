package io.goalmanager.asl;

import org.junit.jupiter.api.Test;

import java.nio.file.Files;
import java.util.List;

import static io.goalmanager.asl.AslTestSupport.CONFORMANCE;
import static io.goalmanager.asl.AslTestSupport.RESOURCES;
import static io.goalmanager.asl.AslTestSupport.SYNTAX_ERROR_CASE;
import static io.goalmanager.asl.AslTestSupport.load;
import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

/** AslLoader problems: exact positions, plain messages, and nothing loaded from a file with an error. */
class AslLoaderErrorTest {

    /** The problems of {@code text} as {@code LINE:COLUMN: message}; asserts that nothing loaded. */
    private static List<String> errors(String text) {
        LoadResult r = load(text);
        assertThat(r.ok()).as("expected errors in\n%s", text).isFalse();
        assertThat(r.definitions()).as("a file with an error loads nothing").isEmpty();
        return r.problems().stream().map(p -> p.line() + ":" + p.column() + ": " + (p.isError() ? "" : "warning: ") + p.message())
                .toList();
    }

    /** A body inside an action whose header is line 1: the body starts on line 2. */
    private static List<String> bodyErrors(String body) {
        return errors("() = a() {\n" + body + "\n}\n");
    }

    /** The problems of {@code text}, which must load (warnings only). */
    private static List<String> warnings(String text) {
        LoadResult r = load(text);
        assertThat(r.ok()).as("expected no error in\n%s\n%s", text, r.problems()).isTrue();
        assertThat(r.definitions()).isNotEmpty();
        assertThat(r.problems()).allSatisfy(p -> assertThat(p.isError()).isFalse());
        return r.problems().stream().map(p -> p.line() + ":" + p.column() + ": " + p.message()).toList();
    }

    private static List<String> bodyWarnings(String body) {
        return warnings("() = a() {\n" + body + "\n}\n");
    }

    private static final String HOLDS_ANY = "; variables of this type hold any value";
    private static final String CLASS_PATH = ": not on the class path: add its jar or folder to GOAL_MANAGER_CLASSPATH,"
            + " where -component classes come from too";

    @Test
    void anUnknownTypeIsAWarningWithAHintAndTheVariableHoldsAnyValue() {
        assertThat(warnings("() = a(Foo ?x) { }"))
                .containsExactly("1:8: unknown type 'Foo' (import it, or write its full name with the package)" + HOLDS_ANY);
        assertThat(warnings("() = a(List ?x) { }"))
                .containsExactly("1:8: unknown type 'List' (import java.util.List, or write the full name)" + HOLDS_ANY);
        assertThat(bodyWarnings("  com.nowhere.Thing !t;")).containsExactly("2:3: unknown type 'com.nowhere.Thing'"
                + CLASS_PATH + HOLDS_ANY);
        assertThat(bodyWarnings("  java.util.Array !a;"))
                .containsExactly("2:3: unknown type 'java.util.Array': the Java platform has no such class" + HOLDS_ANY);
        assertThat(bodyWarnings("  edu.tufts.hrilab.action.goal.PriorityTier !p;")).containsExactly(
                "2:3: unknown type 'edu.tufts.hrilab.action.goal.PriorityTier': a DIARC class this Goal Manager has"
                        + " no counterpart for" + HOLDS_ANY);
        io.goalmanager.asl.ast.Role x = AslTestSupport.single("() = a(javax.vecmath.Point3d[] ?x) { }").inputs().get(0);
        assertThat(x.type().type()).isEqualTo(Object[].class);
        assertThat(x.type().missing()).isEqualTo("javax.vecmath.Point3d");
    }

    @Test
    void anUnknownImportIsAWarningReportedOnceNotAtEveryUse() {
        assertThat(warnings("import foo.Bar;\nimport foo.Baz as Q;\n() = a(Bar ?x, Q ?y) { Bar !b; }"))
                .containsExactly("1:8: unknown class 'foo.Bar' in import" + CLASS_PATH + HOLDS_ANY,
                        "2:8: unknown class 'foo.Baz' in import" + CLASS_PATH + HOLDS_ANY);
        io.goalmanager.asl.ast.ActionDefinition d = AslTestSupport.single("import foo.Baz as Q;\n() = a(Q ?y) { }");
        assertThat(d.inputs().get(0).type().missing()).as("the full name, for writing it back").isEqualTo("foo.Baz");
    }

    @Test
    void duplicateRoleAndMisnamedRoles() {
        assertThat(errors("() = a(Symbol ?x, Symbol ?x) { }")).containsExactly("1:26: duplicate role ?x");
        assertThat(errors("() = a(Symbol !x) { }"))
                .containsExactly("1:15: a role is named ?name, not !x (! marks local variables)");
        assertThat(errors("() = a(Symbol ?x, Symbol ?actor) { }"))
                .containsExactly("1:26: ?actor is the implicit first role of every action and cannot be declared here");
    }

    @Test
    void orBlocksNeedTwoConditionsOfOneKind() {
        assertThat(bodyErrors("  conditions : { or : { pre : p(); } }"))
                .containsExactly("2:18: an or block needs at least two conditions (it has 1)");
        assertThat(bodyErrors("  conditions : { or : { pre : p(); overall : q(); } }"))
                .containsExactly("2:36: an or block cannot mix pre and overall conditions");
    }

    @Test
    void unknownStatusesInCatchAndExitWithASuggestion() {
        assertThat(bodyWarnings("  try { act:x(); } catch (FAIL_PRECONDITONS, !e) { }")).containsExactly(
                "2:27: unknown action status 'FAIL_PRECONDITONS' in catch, did you mean FAIL_PRECONDITIONS?"
                        + " (expected FAIL, FAIL_PRECONDITIONS, ...); this catch takes every failure, as in DIARC");
        assertThat(bodyErrors("  exit(FAIL_NOPE);"))
                .containsExactly("2:8: unknown action status 'FAIL_NOPE' in exit (expected SUCCESS, FAIL, FAIL_PRECONDITIONS, ...)");
        assertThat(bodyErrors("  exit(FAIL_PRECONDITONS);")).containsExactly("2:8: unknown action status"
                + " 'FAIL_PRECONDITONS' in exit, did you mean FAIL_PRECONDITIONS? (expected SUCCESS, FAIL, FAIL_PRECONDITIONS, ...)");
        assertThat(bodyErrors("  try { act:x(); } catch (SUCCESS) { }"))
                .containsExactly("2:27: catch(SUCCESS) never runs: only failures (and CANCEL) are caught");
        assertThat(bodyErrors("  exit(\"FAIL\");"))
                .containsExactly("2:8: exit takes an action status such as FAIL_PRECONDITIONS, or a variable holding one");
    }

    @Test
    void statusNamesInAnyCaseAreTheStatus() {
        List<io.goalmanager.asl.ast.Stmt> body = AslTestSupport.body(
                "  try { act:x(); } catch (fail_preconditions, !e) { exit(fail); } catch (Fail_NotFound) { }");
        io.goalmanager.asl.ast.Stmt.Try t = (io.goalmanager.asl.ast.Stmt.Try) body.get(0);
        assertThat(t.catches()).extracting(io.goalmanager.asl.ast.Stmt.Catch::status)
                .containsExactly("FAIL_PRECONDITIONS", "FAIL_NOTFOUND");
        io.goalmanager.asl.ast.Stmt.Exit exit = (io.goalmanager.asl.ast.Stmt.Exit) t.catches().get(0).body().statements().get(0);
        assertThat(exit.status()).isEqualTo(new io.goalmanager.asl.ast.Expr.Literal(new io.goalmanager.fol.Symbol("FAIL")));
    }

    @Test
    void settingsMustBeKnownWholeAndSetOnce() {
        assertThat(bodyErrors("  speed = 3;")).containsExactly(
                "2:3: unknown setting 'speed' (the settings are benefit, cost, minurg, maxurg and timeout)");
        assertThat(bodyErrors("  benfit = 3;")).containsExactly(
                "2:3: unknown setting 'benfit', did you mean benefit? (the settings are benefit, cost, minurg, maxurg and timeout)");
        assertThat(bodyErrors("  timeout = 1.5;")).containsExactly("2:13: timeout is a whole number of milliseconds (0 for none)");
        assertThat(bodyErrors("  cost = 1;\n  cost = 2;")).containsExactly("3:3: cost is set twice");
    }

    @Test
    void unknownConditionKindsAndEffectTypes() {
        assertThat(bodyErrors("  conditions : { post : p(); }")).containsExactly("2:18: unknown condition kind 'post'"
                + " (conditions are pre, overall and obligation; what an action brings about is written in its effects)");
        assertThat(bodyErrors("  effects : { succes : p(); }")).containsExactly(
                "2:15: unknown effect type 'succes', did you mean success? (the effect types are always, success, failure and nonperf)");
        assertThat(bodyErrors("  conditions : { or : { pre : p(); sometimes : q(); } }")).containsExactly(
                "2:36: unknown condition kind 'sometimes' (conditions are pre, overall and obligation;"
                        + " what an action brings about is written in its effects)");
    }

    @Test
    void declarationsOnlyAtTheTopLevelOfAnAction() {
        assertThat(bodyErrors("  if (true) {\n    conditions : { pre : p(); }\n  }")).containsExactly(
                "3:5: conditions is only allowed at the top level of an action, not inside a block");
        assertThat(bodyErrors("  while (true) {\n    effects : { success : p(); }\n  }")).containsExactly(
                "3:5: effects is only allowed at the top level of an action, not inside a block");
        assertThat(bodyErrors("  try {\n    cost = 2;\n  } finally { }")).containsExactly(
                "3:5: the setting cost is only allowed at the top level of an action, not inside a block");
        assertThat(bodyErrors("  async {\n    locks : arm;\n  }")).containsExactly(
                "3:5: locks is only allowed at the top level of an action, not inside a block");
    }

    @Test
    void readingAVariableNeverDeclaredIsAWarningAtItsFirstUse() {
        String why = " (not a role, and never declared, assigned or bound by a condition): it starts unbound, as in DIARC";
        assertThat(bodyWarnings("  op:log(\"info\", !nope);\n  op:log(\"info\", !nope);"))
                .containsExactly("2:18: unknown variable !nope" + why);
        assertThat(bodyWarnings("  ?nope.act:x();")).containsExactly("2:3: unknown variable ?nope" + why);
        assertThat(bodyWarnings("  while (op:lt(?i, ?target)) { op:++(?i, ?i); }"))
                .containsExactly("2:16: unknown variable ?i" + why, "2:20: unknown variable ?target" + why);
    }

    @Test
    void aMissingSemicolonRightBeforeABraceIsPutInWithAWarning() {
        LoadResult r = load("() = a() {\n  try {\n    exit(FAIL)\n  } finally {\n    op:log(\"info\", \"f\")\n  }\n}\n");
        assertThat(r.ok()).isTrue();
        assertThat(r.problems()).extracting(p -> p.line() + ":" + p.column() + ": " + p.message()).containsExactly(
                "3:15: missing ';' after ')' (before '}'; taken as if it were there, as DIARC does)",
                "5:24: missing ';' after ')' (before '}'; taken as if it were there, as DIARC does)");
        io.goalmanager.asl.ast.Stmt.Try t = (io.goalmanager.asl.ast.Stmt.Try) r.definitions().get(0).body().statements().get(0);
        assertThat(t.body().statements()).hasSize(1);
        assertThat(t.finallyBlock().statements()).hasSize(1);
        // any other syntax error still loads nothing, and a repaired ';' beside it changes nothing
        assertThat(errors("() = a() {\n  op:sleep(1)\n  op:sleep(2);\n}\n")).containsExactly("2:14: missing ';' after ')'");
        assertThat(errors("() = a() {\n  op:sleep(1)\n}\n() = b( {\n}\n")).contains(
                "2:14: warning: missing ';' after ')' (before '}'; taken as if it were there, as DIARC does)");
    }

    @Test
    void lexicalErrors() {
        assertThat(bodyErrors("  op:log(\"info\", \"oops);")).first().isEqualTo("2:18: unterminated string (no closing \")");
        assertThat(errors("() = a() { }\n/* never closed\n() = b() { }")).containsExactly("2:1: unterminated comment (no closing */)");
        assertThat(bodyErrors("  op:sleep(1); #")).containsExactly("2:16: unexpected character '#'");
        assertThat(bodyErrors("  op:sleep(1e999);")).containsExactly("2:12: number 1e999 is too large for a double");
        assertThat(bodyErrors("  op:sleep(99999999999999999999);"))
                .containsExactly("2:12: number 99999999999999999999 is malformed or too large (a long holds at most 19 digits)");
    }

    @Test
    void syntaxErrorsSayWhatWasExpected() {
        assertThat(bodyErrors("  op:sleep(1)\n  op:sleep(2);")).containsExactly("2:14: missing ';' after ')'");
        assertThat(bodyErrors("  act:move(?actor, (;")).first().asString().startsWith("2:20: unexpected '('");
        assertThat(errors("() = a() {\n  op:sleep(1);\n")).containsExactly("3:1: unexpected end of file: the { at 1:10 is never closed");
        assertThat(bodyErrors("  conditions : { pre p(); }")).containsExactly("2:21: missing ':' after 'pre'");
        assertThat(bodyErrors("  !x = ;")).containsExactly("2:8: unexpected ';' after '='");
        assertThat(bodyErrors("  op:log(\"info\" \"x\");")).containsExactly("2:17: unexpected '\"x\"', expected ',' or ')'");
        assertThat(errors("() = a(Symbol) { }")).containsExactly("1:14: unexpected ')', expected the role's name such as ?x after its type");
        assertThat(bodyErrors("  for (!i = 0; !i < 3; !i + 1) { }")).first()
                .isEqualTo("2:27: unexpected '+' after '!i', expected a for update such as !i++, !i += 2 or !i = op:+(!i, 2)");
        assertThat(bodyErrors("  catch (FAIL) { }")).first().isEqualTo("2:3: catch must follow a try block");
        assertThat(bodyErrors("  else { }")).first().isEqualTo("2:3: else and elseif must follow an if block");
        assertThat(errors("() = a() {\n  if (op:f()) {\n    op:g();\n\n}\n() = b() { }\n"))
                .containsExactly("6:1: a new action starts here, but the { at 1:10 is never closed");
        assertThat(errors("() = a() {\n  op:sleep(1);\n  }\n  op:sleep(2);\n}\n() = b() {\n  op:sleep(3);\n}\n"))
                .containsExactly("4:3: unexpected 'op' outside any action (the action before it ended with the } at 3:3;"
                        + " is there one } too many?)");
        assertThat(errors("() = a() { }\n}")).containsExactly(
                "2:1: unexpected '}' outside any action (one '}' too many, or an earlier error ended the action)");
        assertThat(errors("a() { }")).first().isEqualTo("1:1: unexpected 'a', expected end of file, 'import' or '('"
                + " (an action starts with its return roles: () = name(...) { ... })");
    }

    @Test
    void theSyntaxErrorCaseFailsAtLineEight() {
        String text = "() = fine() {\n  op:log(\"info\", \"should not run\");\n}\n() = broken( {\n  op:log(\"info\", \"x\");\n}\n";
        assertThat(errors(text)).containsExactly("4:13: missing ')' after '('");
        assumeTrue(Files.isDirectory(CONFORMANCE), "no conformance cases next to this checkout");
        LoadResult r = new AslLoader().load(CONFORMANCE.resolve(SYNTAX_ERROR_CASE));
        assertThat(r.definitions()).isEmpty();
        assertThat(r.errors()).isNotEmpty();
        assertThat(r.errors()).extracting(AslProblem::toString)
                .containsExactly(CONFORMANCE.resolve(SYNTAX_ERROR_CASE) + ":8:13: missing ')' after '('");
    }

    @Test
    void anActionDefinedTwiceInOneFile() {
        assertThat(errors("() = a() { }\n() = a() { }"))
                .containsExactly("2:6: action a with 0 argument(s) is defined twice in this file (first at line 1)");
    }

    @Test
    void misusedCallsAndHooks() {
        assertThat(bodyErrors("  ?actor.op:log(\"info\", \"x\");")).containsExactly("2:3: an operator call op: takes no actor prefix");
        assertThat(bodyErrors("  Predicate !p = at(a);\n  act:!p;")).containsExactly(
                "3:7: the name of an act: call cannot be a variable (a predicate held in a variable is pursued with goal:!p)");
        assertThat(bodyErrors("  Predicate !p = at(a);\n  goal:!p(1);")).containsExactly(
                "3:11: goal:!p takes no arguments: !p holds the whole predicate");
        assertThat(bodyErrors("  onInterrupt : { cancel : op:log(\"info\", \"x\"); }"))
                .containsExactly("2:28: an onInterrupt hook calls act:, tsc: or goal:, not op:");
        assertThat(bodyErrors("  onInterrupt : { cancel : reset; }")).containsExactly("2:28: reset is only allowed as the resume hook");
        assertThat(bodyErrors("  (!a, !b) = async { }")).containsExactly("2:3: async gives one value; assign it to one variable");
        assertThat(bodyErrors("  try { act:x(); }")).containsExactly("2:3: try needs a catch or a finally block");
        assertThat(bodyErrors("  for (!i = 0; !j lt 3; !i++) { }")).containsExactly("2:16: the for condition must test the loop variable !i");
        assertThat(bodyErrors("  for (!i = 0; !i lt 3; !j++) { }")).containsExactly("2:25: the for update must change the loop variable !i");
    }

    @Test
    void everyErrorOfAFileIsReportedInPositionOrder() {
        LoadResult r = new AslLoader().load(RESOURCES.resolve("errors").resolve("several-errors.asl"));
        assertThat(r.definitions()).isEmpty();
        assertThat(r.errors()).extracting(p -> p.line() + ":" + p.column()).containsExactly("4:5", "9:10", "12:5", "14:18");
        assertThat(r.errors()).allSatisfy(p -> assertThat(p.toString()).startsWith(RESOURCES.resolve("errors")
                .resolve("several-errors.asl") + ":" + p.line() + ":" + p.column() + ": "));
    }

    @Test
    void warningsDoNotStopLoading() {
        AslLoader loader = new AslLoader(null, name -> name.equals("log"));
        LoadResult r = loader.load("() = a() {\n  op:log(\"info\", \"x\");\n  op:nope(1);\n}\n", "w.asl");
        assertThat(r.ok()).isTrue();
        assertThat(r.definitions()).hasSize(1);
        assertThat(r.problems()).extracting(AslProblem::toString)
                .containsExactly("w.asl:3:6: warning: unknown operator op:nope (the step will fail with FAIL_NOTFOUND)");
        LoadResult both = loader.load("() = a() {\n  op:nope(1);\n  cost = 1; cost = 2;\n}\n", "w.asl");
        assertThat(both.definitions()).isEmpty();
        assertThat(both.problems()).extracting(AslProblem::isError).containsExactly(false, true);
    }

    @Test
    void oneBadActionStopsTheWholeFile() {
        assertThat(errors("() = good() { op:sleep(1); }\n() = bad(Symbol ?x, Symbol ?x) { }\n() = alsoGood() { }")).hasSize(1);
    }
}
