package io.goalmanager.execution;

import io.goalmanager.action.ActionStatus;
import io.goalmanager.db.Operator;
import io.goalmanager.db.OperatorDatabase;
import io.goalmanager.goal.GoalStatus;
import io.goalmanager.operators.BinaryFunction;
import io.goalmanager.testsupport.ScriptRun;
import io.goalmanager.testsupport.ScriptRun.Outcome;
import org.junit.jupiter.api.Test;

import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * The interpreter's fast paths (two-argument operator calls without an argument array, stores of
 * values already of the declared class, int loop comparisons, loop bodies run in the loop) give
 * exactly what the general paths give.
 */
class InterpreterFastPathsTest {
    private final List<Object[]> kept = new CopyOnWriteArrayList<>();

    private ScriptRun start() {
        ScriptRun run = ScriptRun.with().start();
        OperatorDatabase ops = run.gm().getOperatorDatabase();
        // op:pick: two overloads taking their arguments one by one, one through an array
        ops.register(new Operator("pick", new Class<?>[] {int.class, int.class}, false, true,
                (BinaryFunction) (c, a, b) -> "ints " + a + " " + b));
        ops.register(new Operator("pick", new Class<?>[] {Double.class, Object.class}, false, true,
                (BinaryFunction) (c, a, b) -> "double-object " + a + " " + b));
        ops.register(new Operator("pick", new Class<?>[] {String.class, String.class}, false, true,
                (c, a) -> "strings " + a[0] + " " + a[1]));
        ops.register(new Operator("keep", new Class<?>[] {Object.class, Object.class}, false, false,
                (c, a) -> kept.add(a)));
        assertThat(run.gm().loadScriptText(ScriptRun.resourceText("asl/execution/fastpaths.asl"), "fastpaths.asl").ok())
                .isTrue();
        return run;
    }

    private List<String> run(String goal) {
        try (ScriptRun run = start()) {
            Outcome o = run.goal(goal);
            assertThat(o.status()).as(o.toString()).isEqualTo(GoalStatus.SUCCEEDED);
            return o.messages();
        }
    }

    @Test
    void oneSiteChoosesTheOverloadByTheClassesOfEachCall() {
        assertThat(run("pickSite()")).containsExactly("0: ints 1 2", "1: double-object 1.5 s", "2: strings p q",
                "3: ints 3 4");
    }

    @Test
    void anOperatorTakingAnArrayGetsAFreshOneOnEveryCall() {
        run("keepSite()");
        assertThat(kept).hasSize(3);
        assertThat(kept.get(0)).containsExactly(0, "x");
        assertThat(kept.get(1)).containsExactly(1, "x");
        assertThat(kept.get(2)).containsExactly(2, "x");
    }

    @Test
    void nullArgumentsAreResolvedAgainOnEveryCall() {
        assertThat(run("nullsAtASite()")).containsExactly("0 same true", "1 same true", "2 same true");
    }

    @Test
    void storesConvertToTheDeclaredTypeUnlessTheValueIsOfItsClass() {
        assertThat(run("typedStores()")).containsExactly("2.0 2 5 7 3",
                "class java.lang.Double class java.lang.Integer class java.lang.Integer class java.lang.Integer",
                "3.0 3");
    }

    @Test
    void aValueThatCannotBeConvertedFailsTheStoreWithBadValue() {
        try (ScriptRun run = start()) {
            Outcome o = run.goal("badTypedStore()");
            assertThat(o.status()).isEqualTo(GoalStatus.FAILED);
            assertThat(o.failCondition()).startsWith("badValue(");
        }
    }

    @Test
    void loopComparisonsOnIntsAndMixedNumbers() {
        assertThat(run("forComparisons()")).containsExactly("le 0", "le 1", "le 2", "gt 3", "gt 2",
                "lt-double 0", "lt-double 1", "ge-double 2");
    }

    @Test
    void aFailingStepInALoopBodyFailsAsInAPlainBlock() {
        try (ScriptRun run = start()) {
            Outcome block = run.goal("failInBlock()");
            Outcome inFor = run.goal("failInFor()");
            Outcome inWhile = run.goal("failInWhile()");
            assertThat(block.actionStatus()).isEqualTo(ActionStatus.FAIL);
            assertThat(block.failCondition()).contains("IllegalArgumentException");
            assertThat(inFor.actionStatus()).isEqualTo(block.actionStatus());
            assertThat(inFor.failCondition()).isEqualTo(block.failCondition());
            assertThat(inFor.messages()).containsExactly("round 0");
            assertThat(inWhile.failCondition()).isEqualTo(block.failCondition());
            assertThat(inWhile.messages()).containsExactly("round 0");
        }
    }
}
