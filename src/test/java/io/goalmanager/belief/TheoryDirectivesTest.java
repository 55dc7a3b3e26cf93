package io.goalmanager.belief;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.fol.Predicate;
import io.goalmanager.state.StateMachine;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

/**
 * Directives of a Prolog file ({@code -beliefinit}, {@code StateMachine.loadProlog}) run in the
 * same sandbox as queries, within the same bounds, before anything of the file is loaded: a
 * refused, failing or endless one is a load error at its position and loads nothing.
 */
class TheoryDirectivesTest {
    @TempDir
    Path dir;
    private final PrologBelief belief = new PrologBelief(PrologLimits.DEFAULT.withTimeoutMillis(20_000));

    @AfterEach
    void close() {
        belief.close();
    }

    private Path file(String name, String text) throws IOException {
        Path f = dir.resolve(name);
        Files.writeString(f, text);
        return f;
    }

    private void assertNothingLoaded() {
        assertThat(belief.size()).isZero();
        assertThat(belief.rules()).isEmpty();
        assertThat(belief.holds(Predicate.parse("ok(1)"))).isFalse();
    }

    @Test
    void haltInABeliefFileIsAPositionedLoadErrorAndLoadsNothing() throws IOException {
        Path f = file("world.pl", "ok(1).\n  :- halt.\nok(2).\nrule(X) :- ok(X).\n");
        assertThatThrownBy(() -> belief.loadProlog(f)).isInstanceOf(BeliefException.class)
                .hasMessageStartingWith(f + ":2:3: directive halt: halt/0 is not available in the belief");
        assertNothingLoaded();
        // the process is still here, and the belief still loads good text
        belief.loadTheory("ok(1).\n", "good.pl");
        assertThat(belief.holds(Predicate.parse("ok(1)"))).isTrue();
    }

    @ParameterizedTest
    @ValueSource(strings = {
        ":- load_library('alice.tuprolog.lib.OOLibrary').",
        ":- load_library('alice.tuprolog.lib.IOLibrary').",
        ":- consult('other.pl').",
        ":- include('other.pl').",
        ":- set_prolog_flag(occursCheck, off).",
        ":- initialization(halt).",
        ":- halt(0).",
        ":- assertz(ok(3)), halt.",
        ":- forall(text_term(\"halt\", G), call(G)).",
        ":- catch(load_library('alice.tuprolog.lib.OOLibrary'), _, fail).",
        ":- solve(halt).",
        ":- agent('ok(9).').",
        ":- java_object('java.io.File', ['canary'], F), java_call(F, createNewFile, _).",
        ":- text_from_file('/etc/hostname', T)."})
    void aDirectiveOutsideTheSandboxIsALoadError(String directive) throws IOException {
        Path f = file("d.pl", "ok(1).\n\n" + directive + "\nok(2).\n");
        assertThatThrownBy(() -> belief.loadProlog(f)).isInstanceOf(BeliefException.class)
                .hasMessageStartingWith(f + ":3:1: directive ");
        assertNothingLoaded();
        assertThat(dir.resolve("canary")).doesNotExist();
        assertThat(Path.of("canary")).doesNotExist();
    }

    @Test
    void anUnknownPredicateInADirectiveSaysSo() {
        assertThatThrownBy(() -> belief.loadTheory("ok(1).\n:- java_object('java.io.File', [x], F).\n", "j.pl"))
                .isInstanceOf(BeliefException.class)
                .hasMessageStartingWith("j.pl:2:1: directive java_object(")
                .hasMessageEndingWith("failed: java_object/3 is no predicate of the belief"
                        + " (it has no Java, I/O or other tuProlog libraries)");
    }

    @Test
    void anEndlessDirectiveIsBoundedLikeAQuery() {
        belief.setLimits(PrologLimits.DEFAULT.withMaxInferences(20_000).withTimeoutMillis(60_000));
        assertThatThrownBy(() -> belief.loadTheory("ok(1).\nloop :- loop.\n:- loop.\n", "loop.pl"))
                .isInstanceOf(BeliefException.class)
                .hasMessage("loop.pl:3:1: directive loop exceeded 20000 inferences");
        assertNothingLoaded();
    }

    @Test
    void directivesThatHoldCheckTheFileAsLoaded() {
        belief.loadTheory("ok(1).\nrule(X) :- ok(X).\n:- rule(1).\n:- \\+ ok(2), findall(X, ok(X), [1]).\n"
                + ":- initialization(ok(1)).\n:- dynamic(seen/1).\n:- assertz(seen(hall)).\n", "fine.pl");
        assertThat(belief.holds(Predicate.parse("rule(1)"))).isTrue();
        assertThat(belief.holds(Predicate.parse("seen(hall)"))).isTrue();
    }

    @Test
    void theStateMachineAndTheGoalManagerReportTheSameError() throws IOException {
        Path f = file("init.pl", "ok(1).\n:- halt.\n");
        try (StateMachine sm = new StateMachine()) {
            assertThatThrownBy(() -> sm.loadProlog(f)).isInstanceOf(BeliefException.class)
                    .hasMessageStartingWith(f + ":2:1: directive halt: halt/0 is not available");
            assertThat(sm.getBelief().size()).isZero();
        }
        assertThatThrownBy(() -> GoalManagerImpl.builder().beliefInit(f).build())
                .hasMessageContaining(f + ":2:1: directive halt: halt/0 is not available");
    }
}
