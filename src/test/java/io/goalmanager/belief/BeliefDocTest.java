package io.goalmanager.belief;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.fol.Predicate;
import org.junit.jupiter.api.Test;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

/** The examples of {@code docs/belief.md} load, answer and fail as the page says. */
class BeliefDocTest {
    private static final Path PAGE = Path.of("docs", "belief.md");

    /** The fenced blocks of the page whose info string is {@code kind}, in order. */
    private static List<String> blocks(String kind) throws IOException {
        List<String> out = new ArrayList<>();
        StringBuilder cur = null;
        for (String line : Files.readAllLines(PAGE)) {
            if (cur == null && line.equals("```" + kind)) {
                cur = new StringBuilder();
            } else if (cur != null && line.equals("```")) {
                out.add(cur.toString());
                cur = null;
            } else if (cur != null) {
                cur.append(line).append('\n');
            }
        }
        return out;
    }

    @Test
    void theBeliefFileLoadsAndAnswers() throws IOException {
        List<String> files = blocks("prolog");
        assertThat(files).hasSize(1);
        try (PrologBelief b = new PrologBelief()) {
            b.loadTheory(files.get(0), "house.pl");
            assertThat(b.query(Predicate.parse("reachable(X)"))).hasSize(3);
            assertThat(b.holds(Predicate.parse("free(office)"))).isTrue();
            b.assertFact(Predicate.parse("at(mug,office)"));
            assertThat(b.holds(Predicate.parse("free(office)"))).isFalse();
            assertThat(b.holds(Predicate.parse("route('===>'(hallway, lab))"))).isTrue();
            assertThat(b.holds(Predicate.parse("visited(hallway)"))).isTrue();
        }
    }

    @Test
    void theRefusedDirectiveGivesThePagesMessage() throws IOException {
        String bad = blocks("prolog-refused").get(0);
        String message = blocks("text").get(0).trim();
        try (PrologBelief b = new PrologBelief()) {
            assertThatThrownBy(() -> b.loadTheory(bad, "bad.pl")).isInstanceOf(BeliefException.class).hasMessage(message);
            assertThat(b.size()).isZero();
        }
    }

    @Test
    void theBoundsAreSetAsThePageShows() throws IOException {
        assertThat(blocks("java").get(0)).contains(".beliefLimits(PrologLimits.DEFAULT.withTimeoutMillis(500)"
                + ".withMaxInferences(1_000_000))").contains("setLimits(PrologLimits.DEFAULT.withEngines(2))");
        try (GoalManagerImpl gm = GoalManagerImpl.builder()
                .beliefLimits(PrologLimits.DEFAULT.withTimeoutMillis(500).withMaxInferences(1_000_000))
                .build()) {
            PrologBelief belief = (PrologBelief) gm.getStateMachine().getBelief();
            assertThat(belief.getLimits().timeoutMillis()).isEqualTo(500);
            assertThat(belief.getLimits().maxInferences()).isEqualTo(1_000_000);
            belief.setLimits(PrologLimits.DEFAULT.withEngines(2));
            assertThat(belief.getLimits().engines()).isEqualTo(2);
            assertThatThrownBy(() -> gm.getStateMachine().query("forall(repeat, true)")).isInstanceOf(BeliefException.class)
                    .hasMessageContaining(" exceeded ");
        }
        String page = Files.readString(PAGE);
        PrologLimits d = PrologLimits.DEFAULT;
        assertThat(page).contains(String.format(Locale.ROOT, "| %,d ms |", d.timeoutMillis()), String.format(Locale.ROOT, "| %,d |", d.maxInferences()),
                String.format(Locale.ROOT, "| %,d |", d.maxSolutions()), String.format(Locale.ROOT, "| %,d nodes |", d.maxTermSize()),
                String.format(Locale.ROOT, "| %,d characters |", d.maxAtomLength()), "| " + d.engines() + " |",
                String.format(Locale.ROOT, "| %,d levels |", QueryRun.MAX_DEPTH));
    }
}
