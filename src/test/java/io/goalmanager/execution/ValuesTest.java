package io.goalmanager.execution;

import io.goalmanager.goal.ActionStatus;
import io.goalmanager.goal.GoalStatus;
import io.goalmanager.testsupport.ScriptRun;
import io.goalmanager.testsupport.ScriptRun.Outcome;
import io.goalmanager.testsupport.TestRobot;
import org.junit.jupiter.api.Test;

import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;

/** Return values, defaults, arguments by value, interpolation, declared types, typed symbols (docs/semantics.md#values). */
class ValuesTest {
    private final TestRobot robot = new TestRobot();

    private List<String> run(String goal) {
        try (ScriptRun run = ScriptRun.with().resource("asl/execution/values.asl").component(robot).start()) {
            Outcome o = run.goal(goal);
            assertThat(o.status()).as(o.toString()).isEqualTo(GoalStatus.SUCCEEDED);
            return o.messages();
        }
    }

    @Test
    void singleAndMultipleReturnValues() {
        assertThat(run("returnValues()")).containsExactly("square 49", "divmod 3 2", "first of two 2",
                "primitive 42");
    }

    @Test
    void inputDefaultsAndReturnDefaults() {
        assertThat(run("defaults()")).containsExactly("hello world!", "hello Ada!", "hello Ada?",
                "returns fallback set");
    }

    @Test
    void argumentsArePassedByValueAndScopesAreSeparate() {
        assertThat(run("byValue()")).containsExactly("callee sees 99", "caller keeps 5 caller");
    }

    @Test
    void stringInterpolationEscapesAndUnboundVariables() {
        assertThat(run("strings()")).containsExactly(
                "Hello Jim",
                "escaped !name and ?actor",
                "actor self",
                "unset !unset stays",
                "unknown !neverHeardOf stays",
                "glued JimJim, (Jim)",
                "quote \" and backslash \\ kept",
                "predicate on(mug,table)");
    }

    @Test
    void declaredTypesConvertArgumentsAndAssignments() {
        assertThat(run("conversions()")).containsExactly(
                "inc 3 -> 4",
                "inc 41 -> 42",
                "double 2.5 times two 5.0",
                "int local 3",
                "string local 12 of length 2",
                "boolean from text");
    }

    @Test
    void aGoalsSymbolArgumentIsConvertedToTheDeclaredInt() {
        try (ScriptRun run = ScriptRun.with().resource("asl/execution/values.asl").component(robot).start()) {
            Outcome a = run.goal("inc(self,3)");
            assertThat(a.status()).as(a.toString()).isEqualTo(GoalStatus.SUCCEEDED);
            assertThat(a.messages()).containsExactly("inc 3 -> 4");
            Outcome b = run.goal("inc(\"7\")");
            assertThat(b.status()).as(b.toString()).isEqualTo(GoalStatus.SUCCEEDED);
            assertThat(b.messages()).containsExactly("inc 7 -> 8");
        }
    }

    @Test
    void anArgumentThatDoesNotConvertFailsTheCall() {
        try (ScriptRun run = ScriptRun.with().resource("asl/execution/values.asl").component(robot).start()) {
            Outcome o = run.goal("badConversion()");
            assertThat(o.status()).isEqualTo(GoalStatus.FAILED);
            assertThat(o.actionStatus()).isEqualTo(ActionStatus.FAIL);
            assertThat(o.failCondition()).startsWith("badArgument(inc,");
            assertThat(o.messages()).isEmpty();
        }
    }

    @Test
    void typedSymbolsPrintWithTheirType() {
        assertThat(run("typedSymbols()")).containsExactly("picked cup:physobj", "symbol mug:physobj", "symbol mug",
                "local cup:physobj");
    }

    @Test
    void importedAndAliasedTypes() {
        assertThat(run("aliases()")).containsExactly("alias hello 3");
    }

    @Test
    void localsDeclaredAndInitialisedByACall() {
        assertThat(run("declaredFromCall()")).containsExactly("declared xyz 9");
    }

    @Test
    void aScriptSeesOnlyItsOwnLocals() {
        assertThat(run("ownScope()")).containsExactly("callee sees !secret", "callee has callee's own",
                "caller has caller's");
    }

    @Test
    void numberLiteralsWithTypeSuffixes() {
        assertThat(run("suffixes()")).containsExactly("class java.lang.Long class java.lang.Float "
                + "class java.lang.Double class java.lang.Integer class java.lang.Double");
    }

    @Test
    void assigningAValueThatDoesNotConvertToTheDeclaredTypeFails() {
        try (ScriptRun run = ScriptRun.with().resource("asl/execution/values.asl").component(robot).start()) {
            Outcome o = run.goal("badLocalConversion()");
            assertThat(o.status()).isEqualTo(GoalStatus.FAILED);
            assertThat(o.actionStatus()).isEqualTo(ActionStatus.FAIL);
        }
    }

    @Test
    void exitSuccessAndReturnKeepTheReturnValuesSetSoFar() {
        assertThat(run("earlyEnds()")).containsExactly("failed call leaves 1", "early 5 7");
    }
}
