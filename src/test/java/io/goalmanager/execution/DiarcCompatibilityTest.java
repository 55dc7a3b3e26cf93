package io.goalmanager.execution;

import io.goalmanager.action.ActionStatus;
import io.goalmanager.asl.AslLoader;
import io.goalmanager.asl.LoadResult;
import io.goalmanager.testsupport.DiarcTestHelper;
import io.goalmanager.testsupport.ScriptRun;
import io.goalmanager.testsupport.ScriptRun.Outcome;
import org.junit.jupiter.api.Test;

import java.nio.file.Path;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * What DIARC scripts rely on when they run, each with a script of our own under
 * {@code asl/diarc/}: classes missing from the class path, DIARC's class names as strings,
 * Justifications, DIARC's operators, status names in any case, undeclared variables, a repaired
 * ';', {@code tsc:} arguments as written, observer scripts' bindings, {@code act:assertRule}.
 */
class DiarcCompatibilityTest {
    private static ScriptRun start(String script, Object... components) {
        ScriptRun.Builder b = ScriptRun.with().resource("asl/diarc/" + script);
        for (Object c : components) {
            b.component(c);
        }
        return b.start();
    }

    private static LoadResult load(String script) {
        return new AslLoader().load(Path.of("src/test/resources/asl/diarc", script));
    }

    @Test
    void aVariableOfAMissingClassHoldsAnyValueAndOnlyAStepNeedingTheClassFails() {
        assertThat(load("classes.asl").warnings()).hasSize(3);
        try (ScriptRun run = start("classes.asl")) {
            assertThat(run.succeeded("holdsAnyValue()").messages()).containsExactly("p=any value at all q=[a pose]");
            Outcome o = run.failed("needsTheClass()", ActionStatus.FAIL);
            assertThat(o.failCondition()).isEqualTo("exception(\"java.lang.ClassNotFoundException\",\"javax.vecmath.Point3d:"
                    + " not on the class path: add its jar or folder to GOAL_MANAGER_CLASSPATH, where -component classes"
                    + " come from too\")");
        }
    }

    @Test
    void diarcClassNamesAsStringsAreThisProjectsTypes() {
        try (ScriptRun run = start("names.asl")) {
            assertThat(run.succeeded("classNamesAsStrings()").messages()).containsExactly(
                    "text(Y) X pair(X,X) justification(text(Y),false) false true",
                    "class io.goalmanager.fol.Predicate",
                    "class io.goalmanager.fol.Justification");
        }
    }

    @Test
    void aJustificationIsTestedAsItsTruthValue() {
        DiarcTestHelper helper = new DiarcTestHelper();
        try (ScriptRun run = start("names.asl", helper)) {
            assertThat(run.succeeded("justificationsAreTruthValues()").messages())
                    .containsExactly("justification(succeeded(tsc4),true) true [succeeded(tsc4)]");
            assertThat(helper.calls).containsExactly("tsc_justification_true()", "tsc_justification_false()",
                    "act_justification_true()", "act_justification_false()", "tsc4()");
        }
    }

    @Test
    void exitWithAJustificationFailsWithItsReasonsAndACatchGivesOneBack() {
        try (ScriptRun run = start("names.asl")) {
            Outcome exit = run.failed("exitsWithAJustification()", ActionStatus.FAIL_POSTCONDITIONS);
            assertThat(exit.failCondition()).isEqualTo("not(open(door))");
            assertThat(run.succeeded("catchesIntoAJustification()").messages()).containsExactly(
                    "caught justification(open(door),false), because [not(open(door))]",
                    "an undeclared catch variable holds the condition: not(open(door))");
        }
    }

    @Test
    void diarcsFolAndFactoryOperators() {
        try (ScriptRun run = start("operators.asl")) {
            assertThat(run.succeeded("folOperators()").messages()).containsExactly(
                    "at 3 robot:agent [robot:agent, X, kitchen] [X]",
                    "equalsValue ignores semantic types",
                    "isVariable");
            assertThat(run.succeeded("factoryOperators()").messages()).containsExactly(
                    "symbols cup:physobj mug:physobj two words variables ?x Y:location",
                    "fol on(a,b) Z cup",
                    "predicates on(a,B) on(cup:physobj,mug:physobj) near(cup:physobj)",
                    "negated not(on(a,B)) on(a,B) not(on(cup:physobj,mug:physobj)) not(near(cup:physobj))");
            Outcome bad = run.failed("notAVariable()", ActionStatus.FAIL);
            assertThat(bad.failCondition()).isEqualTo(
                    "exception(\"java.lang.IllegalArgumentException\",\"'cup' is not a variable name (X, ?x or !x)\")");
        }
    }

    @Test
    void statusNamesInAnyCaseAndAMisspeltCatchThatTakesEveryFailure() {
        try (ScriptRun run = start("statuses.asl")) {
            Outcome o = run.failed("lowerCaseStatuses()", ActionStatus.FAIL);
            assertThat(o.messages()).containsExactly("caught not(never(self))");
            assertThat(o.failCondition()).isEqualTo("lowered(self)");
            assertThat(run.succeeded("misspeltCatchTakesEveryFailure()").messages()).containsExactly("taken");
        }
    }

    @Test
    void undeclaredVariablesStartUnbound() {
        assertThat(load("undeclared.asl").warnings()).extracting(p -> p.line() + ":" + p.column())
                .containsExactly("3:18", "3:22", "12:18");
        try (ScriptRun run = start("undeclared.asl")) {
            assertThat(run.succeeded("countsWithoutDeclarations()").messages())
                    .containsExactly("never bound: ?i", "head is null: true", "got null: true");
        }
    }

    @Test
    void aRepairedSemicolonRunsAsWritten() {
        assertThat(load("semicolons.asl").warnings()).hasSize(2);
        try (ScriptRun run = start("semicolons.asl")) {
            Outcome o = run.failed("finallyRunsAfterExit()", ActionStatus.FAIL);
            assertThat(o.messages()).containsExactly("finally ran");
        }
    }

    @Test
    void tscPassesExactlyTheArgumentsWritten() {
        DiarcTestHelper helper = new DiarcTestHelper();
        try (ScriptRun run = start("tsc.asl", helper)) {
            run.succeeded("passesWhatIsWritten()");
            assertThat(helper.calls).containsExactly("tsc3(self,one)", "tsc3(self,one)", "tsc3(two,one)", "tsc2(one)");
            Outcome o = run.failed("theActorIsNotAddedForYou()", ActionStatus.FAIL_NOTFOUND);
            assertThat(o.failCondition()).isEqualTo("not(found(tsc3))");
        }
    }

    @Test
    void tscLooksAtTheActorsAgentsPrimitives() {
        DiarcTestHelper hugos = new DiarcTestHelper();
        try (ScriptRun run = ScriptRun.with().resource("asl/diarc/tsc.asl").component(hugos, "agent:hugo").start()) {
            assertThat(run.failed("ownPrimitive()", ActionStatus.FAIL_NOTFOUND).failCondition()).isEqualTo("not(found(tsc1))");
            run.succeeded("hugosPrimitive()");
            assertThat(hugos.calls).containsExactly("tsc1()");
        }
    }

    @Test
    void anObserverScriptIsBoundToWhatItObservesAndItsBindingsBindTheCaller() {
        try (ScriptRun run = start("observers.asl")) {
            assertThat(run.succeeded("observesThings()").messages()).containsExactly(
                    "asked about touching(cup): cup", "cup seen",
                    "asked about touching(plate): plate", "plate not seen",
                    "asked about touching(!x): !x", "touching cup");
            assertThat(run.succeeded("pickTouched(cup)").messages()).containsExactly(
                    "asked about touching(cup): cup", "picked cup");
            run.failed("pickTouched(plate)", ActionStatus.FAIL_PRECONDITIONS);
        }
    }

    @Test
    void assertRuleAddsARuleToTheBelief() {
        try (ScriptRun run = start("rules.asl")) {
            assertThat(run.succeeded("learnsRules()").messages())
                    .containsExactly("self is tired", "not rested before sleeping", "bob rested");
            assertThat(run.holds("tired(self)")).isTrue();
        }
    }
}
