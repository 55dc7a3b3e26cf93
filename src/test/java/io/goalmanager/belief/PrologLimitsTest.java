package io.goalmanager.belief;

import io.goalmanager.fol.Predicate;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

import java.lang.management.ManagementFactory;
import java.lang.management.MemoryMXBean;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

/** Every Prolog evaluation is bounded: time, inferences, solutions, term and atom sizes, memory. */
@Timeout(value = 120, unit = TimeUnit.SECONDS)
class PrologLimitsTest {
    private PrologBelief belief = new PrologBelief(PrologLimits.DEFAULT.withTimeoutMillis(60_000));

    @AfterEach
    void close() {
        belief.close();
    }

    private static Predicate p(String text) {
        return Predicate.parse(text);
    }

    private void limits(PrologLimits l) {
        belief.setLimits(l);
    }

    @Test
    void anEndlessQueryStopsAtItsTimeBound() {
        limits(PrologLimits.DEFAULT.withTimeoutMillis(300).withMaxInferences(Long.MAX_VALUE));
        long t0 = System.nanoTime();
        assertThatThrownBy(() -> belief.query(p("forall(repeat, true)"))).isInstanceOf(BeliefException.class)
                .hasMessage("query forall(repeat,true) exceeded 300 ms");
        long ms = (System.nanoTime() - t0) / 1_000_000;
        assertThat(ms).as("stopped soon after its bound").isBetween(250L, 10_000L);
        // a slow step (findall's append walks its whole list) is no way around the clock
        assertThatThrownBy(() -> belief.query(p("findall(z, repeat, L)"))).isInstanceOf(BeliefException.class)
                .hasMessageContaining("exceeded 300 ms");
        // the belief goes on answering
        belief.assertFact(p("at(mug,kitchen)"));
        assertThat(belief.holds(p("','(at(mug,kitchen), true)"))).isTrue();
    }

    @Test
    void inferencesAreBounded() {
        // a generous clock: on a loaded machine the inference bound must be the one that is hit
        limits(PrologLimits.DEFAULT.withMaxInferences(20_000).withTimeoutMillis(100_000));
        belief.loadTheory("loop(X) :- loop(X).\ngrow(X) :- grow(f(X)).\ncount(N) :- count(s(N)).\n", "loops.pl");
        for (String q : new String[] {"','(repeat, fail)", "loop(1)", "length(L, 100000000)",
            "not(','(repeat, fail))"}) {
            assertThatThrownBy(() -> belief.query(p(q))).as(q).isInstanceOf(BeliefException.class)
                    .hasMessageEndingWith(" exceeded 20000 inferences");
        }
        // a term that nests deeper and deeper is stopped at the depth bound first
        assertThatThrownBy(() -> belief.query(p("count(0)"))).isInstanceOf(BeliefException.class)
                .hasMessage("query count(0) called count/1 with an argument nested deeper than " + QueryRun.MAX_DEPTH);
        assertThatThrownBy(() -> belief.query(p("grow(a)"))).isInstanceOf(BeliefException.class)
                .hasMessageContaining("grow/1 with an argument nested deeper");
        assertThat(belief.holds(p("length('.'(a, '.'(b, '[]')), 2)"))).isTrue();
    }

    @Test
    void solutionsAreBounded() {
        limits(PrologLimits.DEFAULT.withMaxSolutions(1_000));
        assertThatThrownBy(() -> belief.query(p("repeat"))).isInstanceOf(BeliefException.class)
                .hasMessageEndingWith(" has more than 1000 solutions");
        // holds needs one
        assertThat(belief.holds(p("repeat"))).isTrue();
    }

    @Test
    void queriesTheFactStoreAnswersAloneAreBoundedAlike() {
        limits(PrologLimits.DEFAULT.withMaxSolutions(1_000));
        for (int i = 0; i < 1_001; i++) {
            belief.assertFact(p("cell(c" + i + ",free)"));
        }
        assertThatThrownBy(() -> belief.query(p("cell(X,Y)"))).isInstanceOf(BeliefException.class)
                .hasMessage("query cell(X,Y) has more than 1000 solutions");
        assertThatThrownBy(() -> belief.query(p("cell(X,free)"))).isInstanceOf(BeliefException.class)
                .hasMessage("query cell(X,free) has more than 1000 solutions");
        // exactly as many as the bound, a bound argument, a ground question: answered
        belief.retractFact(p("cell(c0,free)"));
        assertThat(belief.query(p("cell(X,free)"))).hasSize(1_000);
        assertThat(belief.query(p("cell(c7,Y)"))).hasSize(1);
        assertThat(belief.holds(p("cell(X,free)"))).isTrue();
    }

    @Test
    void atomsCannotGrowWithoutBound() {
        limits(PrologLimits.DEFAULT.withMaxAtomLength(100_000));
        belief.loadTheory("double(A, 0, A) :- !.\n"
                + "double(A, N, R) :- text_concat(A, A, B), M is N - 1, double(B, M, R).\n", "grow.pl");
        assertThat(belief.holds(p("','(double(x, 10, R), atom_length(R, 1024))"))).isTrue();
        assertThatThrownBy(() -> belief.query(p("double(x, 40, R)"))).isInstanceOf(BeliefException.class)
                .hasMessageContaining("an atom of more than 100000 characters");
        // atom_concat/3 is written in Prolog (lists of characters): its doubling runs into the inference bound
        belief.setLimits(belief.getLimits().withMaxInferences(200_000).withTimeoutMillis(100_000));
        belief.loadTheory("grow(A, 0, A) :- !.\n"
                + "grow(A, N, R) :- atom_concat(A, A, B), M is N - 1, grow(B, M, R).\n", "concat.pl");
        assertThat(belief.holds(p("','(grow(x, 4, R), atom_length(R, 16))"))).isTrue();
        assertThatThrownBy(() -> belief.query(p("','(grow(x, 40, R), atom_length(R, N))"))).isInstanceOf(BeliefException.class)
                .hasMessageContaining("exceeded 200000 inferences");
    }

    /**
     * {@code X = f(A1,A1), A1 = f(A2,A2), ...}: 40 cheap unifications make a term of 2^40 nodes
     * as a tree. Copying, printing, comparing or binding it would never end; it is refused at the
     * first goal that gets it, and an answer holding it is refused too.
     */
    @Test
    void sharedTermsCannotExplode() {
        limits(PrologLimits.DEFAULT.withMaxTermSize(100_000).withTimeoutMillis(100_000));
        String bomb = bomb(40);
        for (String use : new String[] {"copy_term(X, Y)", "'=='(X, Y)", "text_term(T, X)", "'='(Y, X)", "ground(X)",
            "member(X, '[]')", "is(Y, X)", "findall(X, true, L)", "atom_length(X, N)"}) {
            String q = "','(" + bomb + ", " + use + ")";
            assertThatThrownBy(() -> belief.query(p(q))).as(use).isInstanceOf(BeliefException.class)
                    .hasMessageContaining("with an argument of more than 100000 nodes");
        }
        assertThatThrownBy(() -> belief.query(p(bomb))).isInstanceOf(BeliefException.class)
                .hasMessageContaining("an answer has more than 100000 nodes");
        // stopped while holding it: no copy of the bound goal is made on the way out
        limits(belief.getLimits().withMaxInferences(10_000));
        assertThatThrownBy(() -> belief.query(p("','(" + bomb + ", ','(repeat, fail))"))).isInstanceOf(BeliefException.class)
                .hasMessageContaining("exceeded 10000 inferences");
    }

    /** {@code ','(X = f(A1,A1), ','(A1 = f(A2,A2), ... An = a))}. */
    private static String bomb(int n) {
        StringBuilder sb = new StringBuilder();
        String prev = "X";
        for (int i = 1; i <= n; i++) {
            sb.append("','('='(").append(prev).append(", f(A").append(i).append(", A").append(i).append(")), ");
            prev = "A" + i;
        }
        sb.append("'='(").append(prev).append(", a)");
        sb.append(")".repeat(n));
        return sb.toString();
    }

    /**
     * Runaway queries keep a bounded amount alive: sampled while they run to the default inference
     * bound, one that builds a list as fast as it can and one that has findall copy a term of
     * 131,072 nodes again and again keep well under 1 GB more than before, and nothing once
     * stopped.
     */
    @Test
    void aRunawayQueryKeepsMemoryBounded() throws Exception {
        // a generous clock: on a loaded machine the inference bound must be the one that is hit
        limits(PrologLimits.DEFAULT.withTimeoutMillis(100_000));
        String bound = "exceeded " + PrologLimits.DEFAULT.maxInferences() + " inferences";
        assertThat(belief.holds(p("length('.'(a, '[]'), 1)"))).isTrue(); // the engine exists before
        MemoryMXBean mem = ManagementFactory.getMemoryMXBean();
        for (String q : new String[] {"length(L, 100000000)", "','(" + bomb(17) + ", findall(X, repeat, L))"}) {
            System.gc();
            long before = mem.getHeapMemoryUsage().getUsed();
            AtomicLong peak = new AtomicLong(before);
            Thread sampler = new Thread(() -> {
                while (!Thread.currentThread().isInterrupted()) {
                    System.gc();
                    peak.accumulateAndGet(mem.getHeapMemoryUsage().getUsed(), Math::max);
                    try {
                        Thread.sleep(250);
                    } catch (InterruptedException e) {
                        return;
                    }
                }
            }, "memory-sampler");
            sampler.start();
            try {
                assertThatThrownBy(() -> belief.query(p(q))).isInstanceOf(BeliefException.class).hasMessageContaining(bound);
            } finally {
                sampler.interrupt();
                sampler.join();
            }
            System.gc();
            long after = mem.getHeapMemoryUsage().getUsed();
            assertThat((peak.get() - before) >> 20).as("live heap growth while %s ran, MB", q).isLessThan(1024);
            assertThat((after - before) >> 20).as("live heap growth once %s stopped, MB", q).isLessThan(32);
        }
    }
}
