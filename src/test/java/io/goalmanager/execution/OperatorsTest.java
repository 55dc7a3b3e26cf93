package io.goalmanager.execution;

import io.goalmanager.asl.LoadResult;
import io.goalmanager.goal.ActionStatus;
import io.goalmanager.goal.GoalStatus;
import io.goalmanager.testsupport.ScriptRun;
import io.goalmanager.testsupport.ScriptRun.Outcome;
import org.junit.jupiter.api.Disabled;
import org.junit.jupiter.api.Test;

import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;

/** The op: library (docs/semantics.md#operators, docs/language.md#operators). */
class OperatorsTest {
    private static ScriptRun start() {
        return ScriptRun.with().resource("asl/execution/operators.asl").start();
    }

    private static List<String> run(String goal) {
        try (ScriptRun run = start()) {
            Outcome o = run.goal(goal);
            assertThat(o.status()).as(o.toString()).isEqualTo(GoalStatus.SUCCEEDED);
            return o.messages();
        }
    }

    @Test
    void arithmeticGivesDoublesButIncrementDecrementAndRoundGiveInts() {
        assertThat(run("arithmetic()")).containsExactly(
                "5.0 -1.0 6.0 3.5 1.0",
                "sum is class java.lang.Double",
                "5 3, ++ gives class java.lang.Integer",
                "round 3 2 gives class java.lang.Integer",
                "doubles 0.75");
    }

    @Test
    void comparisonsOnNumbersAndSymbols() {
        assertThat(run("comparisons()")).containsExactly(
                "2 lt 10 numerically", "10 gt 9.5", "2 == 2.0", "2 != 3", "ge le geq leq", "apple lt banana",
                "symbols equal", "symbol equals its text", "strict and non-strict", "equals notEquals");
    }

    @Test
    void logicOperatorsIncludingAndWithSeveralArguments() {
        assertThat(run("logic()")).containsExactly("and of three true", "and of one", "or op", "not op",
                "and value false");
    }

    @Test
    void randomNumbersStayInTheHalfOpenRange() {
        assertThat(run("randoms()")).containsExactly("saw 3 true saw 4 true");
    }

    @Test
    void everyLogLevelInAnyCase() {
        try (ScriptRun run = start()) {
            Outcome o = run.goal("logLevels()");
            assertThat(o.status()).isEqualTo(GoalStatus.SUCCEEDED);
            assertThat(run.logs()).containsExactly("TRACE t", "DEBUG d", "INFO i", "WARN w", "ERROR e", "WARN upper",
                    "INFO mixed");
        }
    }

    @Test
    void anUnknownLogLevelFailsTheStep() {
        try (ScriptRun run = start()) {
            Outcome o = run.goal("badLogLevel()");
            assertThat(o.status()).isEqualTo(GoalStatus.FAILED);
            assertThat(o.actionStatus()).isEqualTo(ActionStatus.FAIL);
            assertThat(o.messages()).containsExactly("before");

            Outcome c = run.goal("badLogLevelCaught()");
            assertThat(c.status()).isEqualTo(GoalStatus.SUCCEEDED);
            assertThat(c.messages()).hasSize(1);
            assertThat(c.messages().get(0)).startsWith("caught ").contains("shout");
        }
    }

    @Test
    void javaObjectsAndMethodsWithOverloadResolution() {
        assertThat(run("javaCalls()")).containsExactly(
                "built <abcd5true",
                "max 9 (class java.lang.Integer) and 9.5",
                "valueOf 42 length 2",
                "bigdecimal 1.50 scale 2",
                "upper ROBOT");
    }

    @Test
    void failingJavaCallsFailTheStep() {
        try (ScriptRun run = start()) {
            Outcome a = run.goal("javaCallFails()");
            assertThat(a.status()).isEqualTo(GoalStatus.FAILED);
            assertThat(a.actionStatus()).isEqualTo(ActionStatus.FAIL);
            assertThat(a.failCondition()).startsWith("exception(").contains("NoSuchMethodException");
            Outcome b = run.goal("newObjectFails()");
            assertThat(b.status()).isEqualTo(GoalStatus.FAILED);
            assertThat(b.failCondition()).contains("ClassNotFoundException");
        }
    }

    @Test
    void listOperators() {
        assertThat(run("listOps()")).containsExactly(
                "list [a, x, b, c] size 4 get1 x",
                "set replaced a: [A, x, b, c]",
                "remove by value gave true: [A, x, c]",
                "remove missing gave false",
                "contains",
                "after addAll [A, x, c, d] sub [x, c]",
                "cleared");
    }

    @Test
    void removeWithAnIntegerArgumentRemovesByIndex() {
        // DIARC documents remove(java.util.List<T> list, int index) returns T element, next to remove(List<T>, T) returns
        // boolean; an ASL number is an int literal, as in Java's list.remove(0)
        assertThat(run("removeByIndex()")).containsExactly("remove(list, 0) gave a: [b, c]",
                "remove(list, 1) gave c: [b]");
    }

    @Test
    void setOperators() {
        assertThat(run("setOps()")).containsExactly("add true then false", "set contains x", "removed true size 0");
    }

    @Test
    void mapOperators() {
        assertThat(run("mapOps()")).containsExactly(
                "first put gave null, second 7",
                "get 8, missing key gives null",
                "contains key and value",
                "keys [k] entries [k=8]",
                "removed 8 size 0");
    }

    @Test
    void stringOperators() {
        assertThat(run("stringOps()")).containsExactly("string ops", "isNull");
    }

    @Test
    void anUnknownOperatorWarnsAtLoadAndFailsWithNotFoundWhenItRuns() {
        try (ScriptRun run = start()) {
            LoadResult r = run.gm().getLoadResults().get(0);
            assertThat(r.ok()).isTrue();
            assertThat(r.warnings()).anySatisfy(w -> assertThat(w.toString()).contains("frobnicate"));
            Outcome o = run.goal("unknownOperator()");
            assertThat(o.status()).isEqualTo(GoalStatus.FAILED);
            assertThat(o.actionStatus()).isEqualTo(ActionStatus.FAIL_NOTFOUND);
            assertThat(o.failCondition()).contains("frobnicate");
            assertThat(o.messages()).containsExactly("before");
        }
    }

    @Test
    void anOperatorWithoutAFittingOverloadFails() {
        try (ScriptRun run = start()) {
            Outcome o = run.goal("noOverload()");
            assertThat(o.status()).isEqualTo(GoalStatus.FAILED);
            assertThat(o.actionStatus()).isEqualTo(ActionStatus.FAIL);
        }
    }
}
