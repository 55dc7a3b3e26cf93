package io.goalmanager.goal;

import io.goalmanager.testsupport.ScriptRun;
import io.goalmanager.testsupport.ScriptRun.Outcome;
import org.junit.jupiter.api.Test;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * A goal is checked in the belief's sandbox like any query: {@code halt}, {@code load_library(...)}
 * and friends are state goals whose check is an error for that goal alone; the Goal Manager (and
 * the JVM) go on.
 */
class HostileGoalTest {
    @Test
    void withheldBuiltinsAsGoalsFailThatGoalOnly() {
        try (ScriptRun run = ScriptRun.with().resource("asl/goal/goals.asl").start()) {
            for (String goal : new String[] {"halt", "halt(0)", "load_library('alice.tuprolog.lib.OOLibrary')",
                "call(halt)", "forall(text_term(\"halt\", G), call(G))", "assertz(at(self,moon))",
                "set_prolog_flag(occursCheck, off)", "consult('x.pl')"}) {
                Outcome o = run.goal(goal);
                assertThat(o.status()).as(goal).isEqualTo(GoalStatus.FAILED);
                assertThat(o.failCondition()).as(goal).contains("is not available in the belief");
            }
            // Java's libraries do not exist there: a goal naming one is a state no action reaches
            Outcome java = run.goal("java_object('java.io.File', '.'(x, '[]'), F)");
            assertThat(java.status()).isEqualTo(GoalStatus.FAILED);
            assertThat(run.holds("at(self,moon)")).isFalse();
            assertThat(run.succeeded("walkForward(self)").messages()).containsExactly("self walks forward");
        }
    }
}
