package io.goalmanager.state;

import io.goalmanager.belief.PrologBelief;
import io.goalmanager.fol.Predicate;
import io.goalmanager.testsupport.LogCapture;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;

import static org.assertj.core.api.Assertions.assertThat;

class StateMachineTest {
    private final StateMachine sm = new StateMachine();

    @AfterEach
    void close() {
        sm.close();
    }

    private static Predicate p(String text) {
        return Predicate.parse(text);
    }

    @Test
    void historyRecordsChangesInOrderWithTheirCauses() {
        ChangeCause goal7 = new ChangeCause(7, "pickUp(self,mug)");
        assertThat(sm.assertFact("at(mug,table)")).isTrue();
        assertThat(sm.assertFact(p("holding(self,mug)"), goal7)).isTrue();
        assertThat(sm.assertFact(p("holding(self,mug)"), goal7)).as("no change, no entry").isFalse();
        assertThat(sm.retractFact(p("at(mug,table)"), goal7)).isTrue();
        assertThat(sm.retractFact("at(mug,table)")).isFalse();

        List<StateChange> h = sm.getHistory();
        assertThat(h).extracting(StateChange::getSequence).containsExactly(1L, 2L, 3L);
        assertThat(h).extracting(StateChange::getKind)
                .containsExactly(StateChange.Kind.ASSERT, StateChange.Kind.ASSERT, StateChange.Kind.RETRACT);
        assertThat(h).extracting(c -> c.getFact().toString())
                .containsExactly("at(mug,table)", "holding(self,mug)", "at(mug,table)");
        assertThat(h.get(0).getCause()).isSameAs(ChangeCause.EXTERNAL);
        assertThat(h.get(1).getCause()).isSameAs(goal7);
        assertThat(sm.getHistory(7)).extracting(StateChange::getSequence).containsExactly(2L, 3L);
        assertThat(sm.getHistory(0)).extracting(StateChange::getSequence).containsExactly(1L);
    }

    @Test
    void aPatternRetractRecordsEveryFactItRemoved() {
        sm.assertFact("at(a,kitchen)");
        sm.assertFact("at(b,kitchen)");
        sm.assertFact("at(c,lab)");
        assertThat(sm.retractFact("at(?x,kitchen)")).isTrue();
        List<StateChange> h = sm.getHistory();
        assertThat(h.subList(3, h.size())).extracting(c -> c.getKind() + " " + c.getFact())
                .containsExactly("RETRACT at(a,kitchen)", "RETRACT at(b,kitchen)");
        assertThat(sm.query("at(?x,?y)")).hasSize(1);
    }

    @Test
    void historyKeepsOnlyTheNewestUpToItsLimit() {
        try (StateMachine small = new StateMachine(new PrologBelief(), 3)) {
            for (int i = 1; i <= 5; i++) {
                small.assertFact("n(" + i + ")");
            }
            assertThat(small.getHistory()).extracting(c -> c.getFact().toString())
                    .containsExactly("n(3)", "n(4)", "n(5)");
            assertThat(small.getHistory()).extracting(StateChange::getSequence).containsExactly(3L, 4L, 5L);
        }
        try (StateMachine none = new StateMachine(new PrologBelief(), 0)) {
            none.assertFact("n(1)");
            assertThat(none.getHistory()).isEmpty();
            assertThat(none.holds("n(1)")).isTrue();
        }
    }

    @Test
    void listenersHearEveryChangeAndAFailingOneStopsNothing() {
        List<String> heard = new CopyOnWriteArrayList<>();
        StateListener broken = c -> {
            throw new IllegalStateException("listener bug");
        };
        StateListener recorder = c -> heard.add(c.getKind() + " " + c.getFact() + " " + c.getCause());
        sm.addListener(broken);
        sm.addListener(recorder);
        try (LogCapture log = LogCapture.of(StateMachine.class)) {
            sm.applyEffect(p("at(self,kitchen)"), new ChangeCause(3, "walk"));
            sm.applyEffect(p("not(at(self,kitchen))"), new ChangeCause(3, "walk"));
            sm.assertFact("raining()");
            sm.applyEffect(p("~raining"), ChangeCause.EXTERNAL);
            sm.applyEffect(p("not(at(self,kitchen))"), ChangeCause.EXTERNAL); // nothing to retract: silent
            String why = " failed on %s: java.lang.IllegalStateException: listener bug";
            assertThat(log.messages()).containsExactly(
                    "WARN state listener " + broken + why.formatted("#1 +at(self,kitchen) (goal 3: walk)"),
                    "WARN state listener " + broken + why.formatted("#2 -at(self,kitchen) (goal 3: walk)"),
                    "WARN state listener " + broken + why.formatted("#3 +raining() (external)"),
                    "WARN state listener " + broken + why.formatted("#4 -raining() (external)"));
        }
        assertThat(heard).containsExactly("ASSERT at(self,kitchen) goal 3: walk",
                "RETRACT at(self,kitchen) goal 3: walk", "ASSERT raining() external", "RETRACT raining() external");
        assertThat(sm.holds("raining")).isFalse();
        assertThat(sm.getHistory()).hasSize(4);

        sm.removeListener(recorder);
        sm.removeListener(broken);
        sm.assertFact("x(1)");
        assertThat(heard).hasSize(4);
    }

    @Test
    void listenersMayQueryTheStateTheyAreToldAbout() {
        List<Boolean> seen = new ArrayList<>();
        sm.addListener(c -> seen.add(sm.holds(c.getFact())));
        sm.assertFact("door(open)");
        sm.retractFact("door(open)");
        assertThat(seen).containsExactly(true, false);
    }

    @Test
    void copiesAreIndependentWithTheSameHistoryAndNoListeners(@TempDir Path dir) throws IOException {
        Path rules = dir.resolve("rooms.pl");
        Files.writeString(rules, "reachable(X) :- connected(hallway,X).\n");
        sm.loadProlog(rules);
        sm.assertFact("connected(hallway,kitchen)");
        List<StateChange> heard = new ArrayList<>();
        sm.addListener(heard::add);

        StateMachine sim = sm.copy();
        try {
            assertThat(sim.getHistory()).extracting(StateChange::getSequence).containsExactly(1L);
            sim.assertFact("connected(hallway,lab)");
            sim.retractFact("connected(hallway,kitchen)");
            sm.assertFact("connected(hallway,pantry)");

            assertThat(sim.query("reachable(?r)")).extracting(m -> m.values().iterator().next().toString())
                    .containsExactly("lab");
            assertThat(sm.query("reachable(?r)")).extracting(m -> m.values().iterator().next().toString())
                    .containsExactly("kitchen", "pantry");
            assertThat(sim.getHistory()).extracting(StateChange::getSequence).containsExactly(1L, 2L, 3L);
            assertThat(sm.getHistory()).extracting(StateChange::getSequence).containsExactly(1L, 2L);
            assertThat(heard).as("the copy's changes reach no listener of the original").hasSize(1);
        } finally {
            sim.close();
        }
    }

    @Test
    void aCopysHistoryReadsTheOriginalsAsLongAsItKeepsItThenItsOwn() {
        StateMachine small = new StateMachine(new PrologBelief(), 3);
        try {
            for (String f : new String[] {"a(1)", "a(2)", "a(3)"}) {
                small.assertFact(f);
            }
            StateMachine sim = small.copy();
            sim.assertFact("b(4)");
            assertThat(sim.getHistory()).extracting(StateChange::getSequence).containsExactly(2L, 3L, 4L);
            // a copy of the copy: the original's changes, the first copy's, then its own
            StateMachine sim2 = sim.copy();
            sim2.assertFact("c(5)");
            assertThat(sim2.getHistory()).extracting(c -> c.getFact().toString()).containsExactly("a(3)", "b(4)", "c(5)");
            assertThat(sim2.getHistory(0)).extracting(StateChange::getSequence).containsExactly(3L, 4L, 5L);
            // the original goes on (its own numbers) and drops its oldest changes: the copies no longer show them
            small.assertFact("d(4)");
            small.assertFact("d(5)");
            assertThat(small.getHistory()).extracting(c -> c.getFact().toString()).containsExactly("a(3)", "d(4)", "d(5)");
            assertThat(sim.getHistory()).extracting(c -> c.getFact().toString()).containsExactly("a(3)", "b(4)");
            small.assertFact("d(6)");
            assertThat(sim.getHistory()).extracting(c -> c.getFact().toString()).containsExactly("b(4)");
            assertThat(sim2.getHistory()).extracting(c -> c.getFact().toString()).containsExactly("b(4)", "c(5)");
            sim2.close();
            sim.close();
        } finally {
            small.close();
        }
    }
}
