package io.goalmanager.belief;

import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;

import io.goalmanager.state.ChangeCause;
import io.goalmanager.state.StateMachine;

import static org.assertj.core.api.Assertions.assertThat;

class PrologBeliefConcurrencyTest {
    private static final int THREADS = 8;
    private static final int PER_THREAD = 1_500;

    private static Term item(int thread, int i) {
        return new Predicate("item", new Symbol("t" + thread), new Symbol(Integer.toString(i)));
    }

    /**
     * 8 threads assert their own facts, retract every third one, and query (store-only and through
     * Prolog rules, copying now and then) all along; the final contents must be exactly what the
     * threads left, and no operation may throw.
     */
    @Test
    @Timeout(value = 60, unit = TimeUnit.SECONDS)
    void concurrentChangesAndQueriesLoseNothing() throws Exception {
        PrologBelief belief = new PrologBelief();
        belief.loadTheory("mine(T, I) :- item(T, I).\nhas(T) :- item(T, _).", "rules.pl");
        ExecutorService pool = Executors.newFixedThreadPool(THREADS);
        CountDownLatch start = new CountDownLatch(1);
        List<Future<Integer>> results = new ArrayList<>();
        for (int t = 0; t < THREADS; t++) {
            int thread = t;
            results.add(pool.submit(() -> {
                start.await();
                int seen = 0;
                for (int i = 0; i < PER_THREAD; i++) {
                    assertThat(belief.assertFact(item(thread, i))).isTrue();
                    // what this thread asserted is visible to it at once, from the store and via rules
                    assertThat(belief.holds(item(thread, i))).isTrue();
                    if (i % 3 == 0) {
                        assertThat(belief.retractFact(item(thread, i))).isTrue();
                        assertThat(belief.holds(item(thread, i))).isFalse();
                    }
                    if (i % 3 != 0 && i % 25 == 2) {
                        Predicate q = new Predicate("mine", new Symbol("t" + thread), new Symbol(Integer.toString(i)));
                        assertThat(belief.holds(q)).isTrue();
                        seen += belief.query(Predicate.parse("item(t" + thread + ",?x)")).size();
                    }
                    if (i % 500 == 7) {
                        PrologBelief copy = belief.copy();
                        assertThat(copy.holds(item(thread, i))).isEqualTo(i % 3 != 0);
                        copy.assertFact(item(thread, 1_000_000));
                        copy.close();
                    }
                }
                return seen;
            }));
        }
        start.countDown();
        for (Future<Integer> f : results) {
            assertThat(f.get(60, TimeUnit.SECONDS)).isPositive();
        }
        pool.shutdown();
        assertThat(pool.awaitTermination(10, TimeUnit.SECONDS)).isTrue();

        Set<Term> expected = new HashSet<>();
        for (int t = 0; t < THREADS; t++) {
            for (int i = 0; i < PER_THREAD; i++) {
                if (i % 3 != 0) {
                    expected.add(item(t, i));
                }
            }
        }
        assertThat(belief.facts()).containsExactlyInAnyOrderElementsOf(expected);
        assertThat(belief.size()).isEqualTo(expected.size());
        for (int t = 0; t < THREADS; t++) {
            assertThat(belief.query(Predicate.parse("item(t" + t + ",?x)"))).hasSize(PER_THREAD - PER_THREAD / 3);
            assertThat(belief.holds(Predicate.parse("has(t" + t + ")"))).isTrue();
        }
        belief.close();
    }

    /**
     * A query that never ends by itself holds one engine and nothing else: writes (through the
     * state machine, as effects are applied) complete at once, store queries and another Prolog
     * query answer meanwhile and see the writes, and the endless query gets its own clear error
     * at its bound.
     */
    @Test
    @Timeout(value = 90, unit = TimeUnit.SECONDS)
    void anEndlessQueryHoldsUpNoWriteAndNoOtherQuery() throws Exception {
        PrologBelief belief = new PrologBelief(PrologLimits.DEFAULT.withTimeoutMillis(10_000)
                .withMaxInferences(Long.MAX_VALUE));
        StateMachine state = new StateMachine(belief);
        belief.loadTheory("near(X) :- at(X, kitchen).", "rules.pl");
        state.assertFact("at(mug,kitchen)");
        assertThat(state.holds("near(mug)")).isTrue(); // one engine now, idle
        assertThat(belief.engineInfo()).hasSize(1);
        ExecutorService runner = Executors.newSingleThreadExecutor(r -> new Thread(r, "endless-query"));
        CompletableFuture<Throwable> endless = CompletableFuture.supplyAsync(() -> {
            try {
                belief.query(Predicate.parse("forall(repeat, true)"));
                return null;
            } catch (Throwable t) {
                return t;
            }
        }, runner);
        // it is running once it has taken the idle engine
        long waitUntil = System.nanoTime() + TimeUnit.SECONDS.toNanos(30);
        while (!belief.engineInfo().isEmpty() && System.nanoTime() < waitUntil) {
            Thread.sleep(5);
        }
        assertThat(belief.engineInfo()).as("the endless query holds the engine").isEmpty();
        assertThat(endless).isNotDone();

        long t0 = System.nanoTime();
        assertThat(state.applyEffect(Predicate.parse("at(cup,kitchen)"), ChangeCause.EXTERNAL)).isTrue();
        assertThat(state.applyEffect(Predicate.parse("not(at(mug,kitchen))"), ChangeCause.EXTERNAL)).isTrue();
        assertThat(state.holds("at(cup,kitchen)")).isTrue();
        long writesMs = (System.nanoTime() - t0) / 1_000_000;
        assertThat(writesMs).as("writes and a store query next to the endless query, ms").isLessThan(3_000);
        // a second engine answers a rule query, with the facts as they are now
        long t1 = System.nanoTime();
        assertThat(state.holds("near(cup)")).isTrue();
        assertThat(state.holds("near(mug)")).isFalse();
        long otherMs = (System.nanoTime() - t1) / 1_000_000;
        assertThat(otherMs).as("another Prolog query next to the endless one, ms").isLessThan(6_000);
        assertThat(endless).as("still running: the others did not wait for it").isNotDone();

        Throwable t = endless.get(60, TimeUnit.SECONDS);
        assertThat(t).isInstanceOf(BeliefException.class).hasMessage("query forall(repeat,true) exceeded 10000 ms");
        runner.shutdown();
        assertThat(state.holds("near(cup)")).isTrue();
        state.close();
    }

    /**
     * Ground questions are answered without a lock while no change is under way: while one thread
     * grows a functor's table from empty to 10,000 facts and empties it again (every growth and
     * every backward shift of a removal overlapping the questions), questions of that functor and
     * of a quiet one always get the right answer.
     */
    @Test
    @Timeout(value = 60, unit = TimeUnit.SECONDS)
    void groundQuestionsReadWithoutALockNeverSeeAChangeHalfMade() throws Exception {
        PrologBelief belief = new PrologBelief();
        StateMachine state = new StateMachine(belief);
        Term stable = new Predicate("ready", new Symbol("self"));
        Term kept = item(0, -1);
        state.assertFact(stable, ChangeCause.EXTERNAL);
        state.assertFact(kept, ChangeCause.EXTERNAL);
        int n = 10_000;
        askWhileChanging(() -> {
            for (int round = 0; round < 3; round++) {
                for (int i = 0; i < n; i++) {
                    state.assertFact(item(1, i), ChangeCause.EXTERNAL);
                }
                for (int i = 0; i < n; i++) {
                    state.retractFact(item(1, i), ChangeCause.EXTERNAL);
                }
            }
        }, question -> {
            assertThat(belief.holds(stable)).isTrue();
            assertThat(belief.holds(kept)).isTrue();
            assertThat(belief.holds(item(0, 7))).isFalse();
            assertThat(belief.holds(item(2, question % n))).isFalse();
        });
        assertThat(belief.holds(kept)).isTrue();
        assertThat(belief.holds(item(1, 5))).isFalse();
        assertThat(state.getHistory().size()).isEqualTo(2 + 3 * 2 * n);
        state.close();
    }

    /**
     * The same with many functors whose names collide ("Aa" and "BB" hash alike): the functors come
     * and go while the questions run, so the lock-free question meets the store's functor lookup
     * half changed, in a bin where every name collides; it must still end and answer right.
     */
    @Test
    @Timeout(value = 60, unit = TimeUnit.SECONDS)
    void groundQuestionsReadWithoutALockEndWhileCollidingFunctorsComeAndGo() throws Exception {
        List<String> names = new ArrayList<>();
        for (int bits = 0; bits < 64; bits++) {
            StringBuilder b = new StringBuilder("f");
            for (int k = 0; k < 6; k++) {
                b.append((bits >> k & 1) == 0 ? "Aa" : "BB");
            }
            names.add(b.toString());
        }
        assertThat(names.stream().map(String::hashCode).distinct()).hasSize(1);
        PrologBelief belief = new PrologBelief();
        StateMachine state = new StateMachine(belief);
        Term kept = new Predicate(names.get(0), new Symbol("k"));
        state.assertFact(kept, ChangeCause.EXTERNAL);
        askWhileChanging(() -> {
            for (int round = 0; round < 200; round++) {
                for (int f = 1; f < names.size(); f++) {
                    state.assertFact(new Predicate(names.get(f), new Symbol("v" + round)), ChangeCause.EXTERNAL);
                }
                for (int f = 1; f < names.size(); f++) {
                    state.retractFact(new Predicate(names.get(f), new Symbol("v" + round)), ChangeCause.EXTERNAL);
                }
            }
        }, question -> {
            assertThat(belief.holds(kept)).isTrue();
            String other = names.get(1 + question % (names.size() - 1));
            assertThat(belief.holds(new Predicate(other, new Symbol("never")))).isFalse();
        });
        assertThat(belief.holds(kept)).isTrue();
        assertThat(belief.facts()).containsExactly(kept);
        state.close();
    }

    /**
     * Runs {@code changes} on one thread while two others ask {@code question} (given how many they
     * asked before) until the changes are done; each must have asked at least once, and every
     * question's assertion must hold.
     */
    private static void askWhileChanging(Runnable changes, java.util.function.IntConsumer question) throws Exception {
        CountDownLatch start = new CountDownLatch(1);
        CompletableFuture<Void> writer = CompletableFuture.runAsync(() -> {
            try {
                start.await();
            } catch (InterruptedException e) {
                throw new IllegalStateException(e);
            }
            changes.run();
        });
        ExecutorService readers = Executors.newFixedThreadPool(2);
        try {
            List<Future<Integer>> asked = new ArrayList<>();
            for (int r = 0; r < 2; r++) {
                asked.add(readers.submit(() -> {
                    start.await();
                    int questions = 0;
                    while (!writer.isDone()) {
                        question.accept(questions);
                        questions++;
                    }
                    return questions;
                }));
            }
            start.countDown();
            writer.get(50, TimeUnit.SECONDS);
            for (Future<Integer> f : asked) {
                assertThat(f.get(10, TimeUnit.SECONDS)).isPositive();
            }
        } finally {
            readers.shutdownNow();
        }
    }
}
