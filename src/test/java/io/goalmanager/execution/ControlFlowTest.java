package io.goalmanager.execution;

import io.goalmanager.goal.ActionStatus;
import io.goalmanager.goal.GoalStatus;
import io.goalmanager.testsupport.ScriptRun;
import io.goalmanager.testsupport.ScriptRun.Outcome;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;

/** if/elseif/else, while, do-while, for, foreach, && || ~ and the truth of steps (docs/semantics.md#truth). */
class ControlFlowTest {
    private static ScriptRun control() {
        return ScriptRun.with().resource("asl/execution/control.asl").start();
    }

    /** Runs a goal of control.asl, expects success, returns its log messages. */
    private static List<String> run(String goal) {
        try (ScriptRun run = control()) {
            Outcome o = run.goal(goal);
            assertThat(o.status()).as(o.toString()).isEqualTo(GoalStatus.SUCCEEDED);
            assertThat(o.actionStatus()).isEqualTo(ActionStatus.SUCCESS);
            return o.messages();
        }
    }

    @ParameterizedTest
    @CsvSource({"5, low 5", "10, mid 10", "100, mid 100", "101, high 101", "999, high 999", "1000, huge 1000",
            "-3, low -3"})
    void ifElseifElseTakesExactlyTheFirstTrueBranch(int value, String expected) {
        assertThat(run("branch(" + value + ")")).containsExactly(expected, "after " + value);
    }

    @Test
    void ifWithoutElseSkipsItsBodyWhenFalse() {
        assertThat(run("ifWithoutElse(1)")).containsExactly("positive", "end");
        assertThat(run("ifWithoutElse(0)")).containsExactly("end");
    }

    @Test
    void whileRunsWhileTheConditionHoldsAndNotAtAllWhenItDoesNot() {
        assertThat(run("whileCount(3)")).containsExactly("w0", "w1", "w2", "while done 3");
        assertThat(run("whileCount(0)")).containsExactly("while done 0");
    }

    @Test
    void doWhileRunsItsBodyAtLeastOnce() {
        assertThat(run("doWhileCount(3)")).containsExactly("d0", "d1", "d2", "do done 3");
        assertThat(run("doWhileCount(0)")).containsExactly("d0", "do done 1");
    }

    @Test
    void forWithIncrementAndDecrement() {
        assertThat(run("forPlusPlus()")).containsExactly("i=0", "i=1", "i=2", "i=3");
        assertThat(run("forMinusMinus()")).containsExactly("i=3", "i=2", "i=1", "i=0");
    }

    @Test
    void forWithCompoundUpdatesUsesIntArithmetic() {
        assertThat(run("forPlusEq()")).containsExactly("i=0", "i=3", "i=6", "i=9");
        assertThat(run("forMinusEq()")).containsExactly("i=10", "i=6", "i=2");
        assertThat(run("forTimesEq()")).containsExactly("i=1", "i=3", "i=9", "i=27");
        // integer division: 100 50 25 12 6 3 1, then 0 ends the loop
        assertThat(run("forDivEq()")).containsExactly("i=100", "i=50", "i=25", "i=12", "i=6", "i=3", "i=1");
    }

    @Test
    void forLoopVariableIsAnIntWhileOpArithmeticIsDouble() {
        assertThat(run("forIntArithmetic()")).containsExactly("7 as double 7.0", "3 as double 3.0",
                "1 as double 1.0");
    }

    @Test
    void forWithEqualityComparisons() {
        assertThat(run("forNotEqual()")).containsExactly("i=0", "i=1", "i=2");
        assertThat(run("forEqual()")).containsExactly("i=5", "after 6");
    }

    @Test
    void forAcceptsSymbolicComparisons() {
        assertThat(run("forSymbols()")).containsExactly("a0", "a1", "b0", "b1", "b2", "c2", "c1", "d2", "d1");
    }

    @Test
    void forWhoseConditionIsFalseAtOnceNeverRunsItsBody() {
        assertThat(run("forNeverRuns()")).containsExactly("skipped");
    }

    @Test
    void foreachOverAList() {
        assertThat(run("foreachList()")).containsExactly("item x", "item y", "item z");
    }

    @Test
    void foreachOverASet() {
        assertThat(run("foreachSet()")).containsExactlyInAnyOrder("member 1", "member 2", "member 3");
    }

    @Test
    void foreachOverAMapGivesItsEntries() {
        assertThat(run("foreachMap()")).containsExactlyInAnyOrder("entry a -> 1", "entry b -> 2",
                "set entry a=1", "set entry b=2");
    }

    @Test
    void foreachOverAnArray() {
        assertThat(run("foreachArray()")).containsExactly("part p", "part q", "part r");
    }

    @Test
    void foreachOverAnEmptyCollectionRunsNothing() {
        assertThat(run("foreachEmpty()")).containsExactly("empty done");
    }

    @Test
    void nestedLoopsAndIfs() {
        assertThat(run("nested()")).containsExactly("0-other", "0-b", "1-other", "1-b");
    }

    @Test
    void andOrShortCircuitLeftToRight() {
        assertThat(run("shortCircuit()")).containsExactly(
                "ran L1",                     // false && ... : R1 never runs
                "ran L2", "or true",          // true || ... : R2 never runs
                "ran L3", "ran R3", "and true",
                "ran L4", "ran R4", "or false",
                "ran A", "ran B");            // the chain stops at the first false: C never runs
    }

    @Test
    void notTrueFalseAndStepsWithoutResult() {
        assertThat(run("notAndLiterals()")).containsExactly("true is true", "not false", "not lt",
                "double negation", "not of group", "noResult ran", "void step is true", "variable false");
    }

    @Test
    void aFailingStepInAConditionIsFalseAndDoesNotFailTheScript() {
        assertThat(run("failingConditions()")).containsExactly(
                "failing ran", "if fell through",
                "failing ran", "while skipped",
                "failing ran",
                "failing ran", "or recovered",
                "failing ran", "not of failure",
                "not of missing op",
                "script went on");
    }

    @Test
    void doWhileWithAFailingConditionStopsAfterOneRound() {
        assertThat(run("doWhileFailingCondition()")).containsExactly("body once", "failing ran", "do done");
    }

    @Test
    void forWithACallAsUpdateAndAVariableBound() {
        // op:+ gives a double: the loop variable stays an int
        assertThat(run("forCallUpdate()")).containsExactly("i=0", "i=4", "i=8");
        assertThat(run("forVariableBound(3)")).containsExactly("i=0", "i=1", "i=2");
        assertThat(run("forVariableBound(0)")).isEmpty();
    }

    @Test
    void theBodyOfAForMayChangeItsVariable() {
        assertThat(run("forBodyChangesVariable()")).containsExactly("i=0", "i=2", "i=4", "i=6", "i=8");
    }

    @Test
    void anEndlessWhileEndsWithReturn() {
        assertThat(run("whileTrueWithReturn()")).containsExactly("returning at 3");
    }
}
