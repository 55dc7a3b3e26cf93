package io.goalmanager.belief;

import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;
import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Random;
import java.util.Set;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * A belief and its copies share their fact indexes page by page and bucket by bucket: whichever
 * side writes copies first what it writes. Checked against plain sets: a belief of some tens of
 * thousands of facts (many pages of every table, buckets of every size) and copies of copies,
 * each changed at random (asserts, retracts, compactions), must each keep exactly its own facts.
 */
class CopyOnWriteTest {
    private static final int FACTS = 40_000;

    /** {@code f(oN, rM, kind)}: argument 0 nearly unique, 1 in buckets of about 400, 2 in two huge buckets. */
    private static Predicate fact(int n) {
        return new Predicate("f", new Symbol("o" + n), new Symbol("r" + (n % 97)), new Symbol(n % 2 == 0 ? "even" : "odd"));
    }

    private static void change(PrologBelief b, Set<Term> model, Random rnd, int steps) {
        for (int i = 0; i < steps; i++) {
            Predicate f = fact(rnd.nextInt(FACTS * 2));
            if (rnd.nextInt(3) == 0) {
                assertThat(b.retractFact(f)).isEqualTo(model.remove(f));
            } else {
                assertThat(b.assertFact(f)).isEqualTo(model.add(f));
            }
        }
    }

    private static void check(String who, PrologBelief b, Set<Term> model) {
        assertThat(b.size()).as(who + " size").isEqualTo(model.size());
        assertThat(new HashSet<>(b.facts())).as(who + " facts").isEqualTo(model);
        // through the argument indexes: a bucket of each kind, and a single fact
        for (String q : new String[] {"f(X, r5, Y)", "f(X, Y, odd)", "f(o7, Y, Z)"}) {
            Predicate p = Predicate.parse(q);
            Set<Term> expected = new HashSet<>();
            for (Term t : model) {
                if (matches(p, t)) {
                    expected.add(t);
                }
            }
            List<Map<Variable, Symbol>> got = b.query(p);
            assertThat(got).as(who + " " + q).hasSize(expected.size());
        }
        for (int n = 0; n < FACTS * 2; n += 101) {
            assertThat(b.holds(fact(n))).as(who + " holds " + fact(n)).isEqualTo(model.contains(fact(n)));
        }
    }

    private static boolean matches(Predicate p, Term t) {
        for (int i = 0; i < p.size(); i++) {
            if (p.get(i).isGround() && !p.get(i).equals(t.get(i))) {
                return false;
            }
        }
        return true;
    }

    @Test
    void copiesAndTheirOriginalKeepTheirOwnFactsHoweverEachChanges() {
        Random rnd = new Random(42);
        PrologBelief original = new PrologBelief();
        Set<Term> mOriginal = new HashSet<>();
        for (int n = 0; n < FACTS; n++) {
            original.assertFact(fact(n));
            mOriginal.add(fact(n));
        }
        List<PrologBelief> beliefs = new ArrayList<>(List.of(original));
        List<Set<Term>> models = new ArrayList<>(List.of(mOriginal));
        for (int round = 0; round < 6; round++) {
            // a copy of a random one of them, then every one changes a little (the copy first,
            // then its source: both must copy what they write)
            int from = rnd.nextInt(beliefs.size());
            PrologBelief copy = beliefs.get(from).copy();
            beliefs.add(copy);
            models.add(new HashSet<>(models.get(from)));
            for (int i = beliefs.size() - 1; i >= 0; i--) {
                change(beliefs.get(i), models.get(i), rnd, 3_000 + rnd.nextInt(6_000));
            }
            for (int i = 0; i < beliefs.size(); i++) {
                check("belief " + i + " after round " + round, beliefs.get(i), models.get(i));
            }
        }
        // copies closed: the others keep theirs, and change on
        for (int i = beliefs.size() - 1; i >= 1; i -= 2) {
            beliefs.remove(i).close();
            models.remove(i);
        }
        for (int i = 0; i < beliefs.size(); i++) {
            change(beliefs.get(i), models.get(i), rnd, 20_000);
            check("belief " + i + " at the end", beliefs.get(i), models.get(i));
        }
        beliefs.forEach(PrologBelief::close);
    }

    @Test
    void retractingMostFactsOfACopyCompactsItAloneIntact() {
        PrologBelief original = new PrologBelief();
        Set<Term> all = new HashSet<>();
        for (int n = 0; n < FACTS; n++) {
            original.assertFact(fact(n));
            all.add(fact(n));
        }
        PrologBelief copy = original.copy();
        Set<Term> kept = new HashSet<>(all);
        // far more retracts than asserts: the copy's order and buckets compact (rewritten whole)
        for (int n = 0; n < FACTS; n++) {
            if (n % 10 != 0) {
                assertThat(copy.retractFact(fact(n))).isTrue();
                kept.remove(fact(n));
            }
        }
        check("copy", copy, kept);
        check("original", original, all);
        original.assertFact(fact(FACTS + 1));
        all.add(fact(FACTS + 1));
        check("original after a change", original, all);
        check("copy after the original's change", copy, kept);
        copy.close();
        original.close();
    }
}
