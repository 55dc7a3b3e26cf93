package io.goalmanager.goal;

import io.goalmanager.testsupport.Gate;
import io.goalmanager.testsupport.ScriptRun;
import io.goalmanager.testsupport.ScriptRun.Outcome;
import org.junit.jupiter.api.Test;

import static org.assertj.core.api.Assertions.assertThat;

/** Two Goal Managers in one JVM share nothing (no process-wide singletons). */
class IsolationTest {
    private static final String SCRIPT = """
            () = mark(Symbol ?what) {
              effects : {
                success : marked(?what);
              }
            }
            () = holdDoor() {
              locks : door;
              act:pass("door");
            }
            () = useDoor() {
              locks : door;
              op:log("info", "door used");
            }
            () = pick(Symbol ?obj:physobj) {
              effects : {
                success : held(?obj);
              }
              op:log("info", "picked ?obj");
            }
            """;

    @Test
    void beliefsGoalIdsAndLocksAreNotShared() {
        Gate gate = new Gate();
        try (ScriptRun one = ScriptRun.with().script(SCRIPT).component(gate).start();
             ScriptRun two = ScriptRun.with().script(SCRIPT).start()) {
            Outcome a = one.goal("mark(x)");
            assertThat(a.id()).isEqualTo(1);
            assertThat(one.holds("marked(x)")).isTrue();
            assertThat(two.holds("marked(x)")).isFalse();
            Outcome b = two.goal("mark(y)");
            assertThat(b.id()).as("ids are per goal manager").isEqualTo(1);

            long holder = one.submit("holdDoor()");
            assertThat(gate.awaitReached("door", 5_000)).isTrue();
            Outcome used = two.join(two.submit("useDoor()"), 2_000);
            assertThat(used.status()).as("the other goal manager's lock does not block").isEqualTo(GoalStatus.SUCCEEDED);
            gate.open("door");
            assertThat(one.join(holder).status()).isEqualTo(GoalStatus.SUCCEEDED);
            assertThat(one.gm().getActionDatabase().getEntries("pass")).hasSize(1);
            assertThat(two.gm().getActionDatabase().getEntries("pass")).isEmpty();
        }
    }

    @Test
    void theBeliefIgnoresSemanticTypes() {
        try (ScriptRun run = ScriptRun.with().script(SCRIPT).start()) {
            Outcome o = run.goal("pick(cup:physobj)");
            assertThat(o.status()).as(o.toString()).isEqualTo(GoalStatus.SUCCEEDED);
            assertThat(o.messages()).containsExactly("picked cup:physobj");
            assertThat(run.holds("held(cup)")).isTrue();
            assertThat(run.holds("held(cup:physobj)")).isTrue();
        }
    }
}
