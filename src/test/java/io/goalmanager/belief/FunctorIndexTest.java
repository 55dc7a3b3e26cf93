package io.goalmanager.belief;

import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;
import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Random;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * The fact index against a model (an insertion-ordered set of terms) under long random runs of
 * asserts and retracts, with values chosen to collide: "Aa" and "BB" have the same Java hash, so
 * argument buckets and the fact table hold facts that only the byte keys tell apart.
 */
class FunctorIndexTest {
    private static final String[] VALUES = {"Aa", "BB", "a", "b", "c", "7", "'x y'", "f(Aa)", "f(BB)", "g(a,b)", "é", "日本"};

    private static Symbol value(Random rnd) {
        String v = VALUES[rnd.nextInt(VALUES.length)];
        if (v.startsWith("f(")) {
            return new Term("f", new Symbol(v.substring(2, v.length() - 1)));
        }
        if (v.startsWith("g(")) {
            return new Term("g", new Symbol("a"), new Symbol("b"));
        }
        return new Symbol(v);
    }

    private static Term fact(Random rnd, int arity) {
        List<Symbol> args = new ArrayList<>();
        for (int i = 0; i < arity; i++) {
            args.add(value(rnd));
        }
        return new Predicate("p", args);
    }

    /** A pattern with each argument bound (to a random value) or a fresh variable. */
    private static Term pattern(Random rnd, int arity) {
        List<Symbol> args = new ArrayList<>();
        for (int i = 0; i < arity; i++) {
            args.add(rnd.nextBoolean() ? value(rnd) : new Variable("?v" + i));
        }
        return new Predicate("p", args);
    }

    private static List<Term> expected(LinkedHashSet<Term> model, Term pattern) {
        Pattern p = new Pattern(pattern);
        Symbol[] values = new Symbol[p.slotCount()];
        List<Term> out = new ArrayList<>();
        for (Term t : model) {
            if (p.match(t, values)) {
                out.add(t);
            }
        }
        return out;
    }

    private static List<Term> actual(FunctorIndex idx, Term pattern) {
        Pattern p = new Pattern(pattern);
        Symbol[] values = new Symbol[p.slotCount()];
        List<Term> out = new ArrayList<>();
        for (Term t : idx.candidates(pattern)) {
            if (p.match(t, values)) {
                out.add(t);
            }
        }
        return out;
    }

    private static void check(FunctorIndex idx, LinkedHashSet<Term> model, Random rnd, int arity) {
        assertThat(idx.size()).isEqualTo(model.size());
        assertThat(new ArrayList<>(idx.all())).containsExactlyElementsOf(model);
        for (int q = 0; q < 5; q++) {
            Term pat = pattern(rnd, arity);
            assertThat(actual(idx, pat)).as("candidates of %s", pat).containsExactlyElementsOf(expected(model, pat));
            Term probe = fact(rnd, arity);
            assertThat(idx.contains(probe)).as("contains %s", probe).isEqualTo(model.contains(probe));
        }
    }

    private static void run(int arity, long seed) {
        Random rnd = new Random(seed);
        FunctorIndex idx = new FunctorIndex("p", arity);
        LinkedHashSet<Term> model = new LinkedHashSet<>();
        FunctorIndex snapshot = null;
        List<Term> snapshotModel = null;
        for (int step = 0; step < 20_000; step++) {
            Term f = fact(rnd, arity);
            if (rnd.nextInt(100) < 55) {
                assertThat(idx.add(f)).as("add %s at step %d", f, step).isEqualTo(model.add(f));
            } else {
                assertThat(idx.remove(f)).as("remove %s at step %d", f, step).isEqualTo(model.remove(f));
            }
            if (step % 97 == 0) {
                check(idx, model, rnd, arity);
            }
            if (step % 1_000 == 500) {
                // a clone is independent: later changes to the original do not show in it
                snapshot = idx.cloneIndex();
                snapshotModel = new ArrayList<>(model);
            }
        }
        check(idx, model, rnd, arity);
        assertThat(snapshot).isNotNull();
        assertThat(new ArrayList<>(snapshot.all())).containsExactlyElementsOf(snapshotModel);
    }

    @Test
    void unaryFactsMatchTheModel() {
        run(1, 1);
    }

    @Test
    void binaryFactsMatchTheModel() {
        run(2, 2);
        run(2, 3);
    }

    @Test
    void ternaryFactsMatchTheModel() {
        run(3, 4);
    }

    @Test
    void growingAndShrinkingKeepsOrderAndIndexes() {
        FunctorIndex idx = new FunctorIndex("at", 2);
        LinkedHashSet<Term> model = new LinkedHashSet<>();
        for (int round = 0; round < 3; round++) {
            for (int i = 0; i < 5_000; i++) {
                Term f = new Predicate("at", new Symbol("obj" + i), new Symbol("room" + (i % 7)));
                assertThat(idx.add(f)).isEqualTo(model.add(f));
            }
            for (int i = 0; i < 5_000; i += 1 + (round % 2)) {
                Term f = new Predicate("at", new Symbol("obj" + i), new Symbol("room" + (i % 7)));
                assertThat(idx.remove(f)).isEqualTo(model.remove(f));
            }
            assertThat(new ArrayList<>(idx.all())).containsExactlyElementsOf(model);
            Term room3 = new Predicate("at", new Variable("?o"), new Symbol("room3"));
            assertThat(actual(idx, room3)).containsExactlyElementsOf(expected(model, room3));
            Term obj1 = new Predicate("at", new Symbol("obj1"), new Variable("?r"));
            assertThat(actual(idx, obj1)).containsExactlyElementsOf(expected(model, obj1));
        }
        assertThat(idx.size()).isEqualTo(model.size());
    }

    private static Term atFact(int obj, int rooms) {
        return new Predicate("at", new Symbol("obj" + obj), new Symbol("room" + (obj % rooms)));
    }

    private static void checkLarge(FunctorIndex idx, LinkedHashSet<Term> model, int rooms) {
        assertThat(idx.size()).isEqualTo(model.size());
        assertThat(new ArrayList<>(idx.all())).isEqualTo(new ArrayList<>(model));
        for (int r = 0; r < rooms; r++) {
            Term inRoom = new Predicate("at", new Variable("?o"), new Symbol("room" + r));
            assertThat(actual(idx, inRoom)).as("facts in room%d", r).isEqualTo(expected(model, inRoom));
        }
        for (int o = 0; o < 200; o += 37) {
            Term where = new Predicate("at", new Symbol("obj" + o), new Variable("?r"));
            assertThat(actual(idx, where)).isEqualTo(expected(model, where));
        }
    }

    @Test
    void aFunctorSpanningManyPagesKeepsOrderAndIndexesThroughCompactions() {
        // 120,000 facts in 3 rooms: the table's slots and records, the order list and each room's
        // bucket span several pages; re-asserting moves a fact to the end of the order, and the
        // stale entries this leaves are compacted away, by the order and by a bucket on its own
        int n = 120_000;
        int rooms = 3;
        FunctorIndex idx = new FunctorIndex("at", 2);
        LinkedHashSet<Term> model = new LinkedHashSet<>();
        for (int i = 0; i < n; i++) {
            assertThat(idx.add(atFact(i, rooms))).isTrue();
            model.add(atFact(i, rooms));
        }
        checkLarge(idx, model, rooms);
        Random rnd = new Random(16);
        FunctorIndex clone = null;
        List<Term> cloneModel = null;
        for (int step = 0; step < 300_000; step++) {
            Term f = atFact(rnd.nextInt(n), rooms);
            assertThat(idx.remove(f)).isEqualTo(model.remove(f));
            if (step % 10 != 0) {
                assertThat(idx.add(f)).isTrue();
                model.add(f);
            }
            if (step == 150_000) {
                clone = idx.cloneIndex();
                cloneModel = new ArrayList<>(model);
            }
        }
        checkLarge(idx, model, rooms);
        // only room0's facts move: its bucket's stale entries pass twice its live ones before the
        // order compacts
        for (int step = 0; step < 100_000; step++) {
            Term f = atFact(rooms * rnd.nextInt(n / rooms), rooms);
            if (idx.remove(f)) {
                model.remove(f);
            }
            assertThat(idx.add(f)).isTrue();
            model.add(f);
        }
        checkLarge(idx, model, rooms);
        assertThat(new ArrayList<>(clone.all())).isEqualTo(cloneModel);
    }

    @Test
    void longKeysSurviveTheTableGrowingAndShifting() {
        // short and long keys mixed: the long ones move with their slots when the table grows
        // and when a deletion shifts a run back
        FunctorIndex idx = new FunctorIndex("at", 2);
        LinkedHashSet<Term> model = new LinkedHashSet<>();
        for (int i = 0; i < 600; i++) {
            String name = i % 2 == 0 ? "o" + i : "a_rather_long_object_name_" + i;
            Term f = new Predicate("at", new Symbol(name), new Symbol("room" + (i % 5)));
            assertThat(idx.add(f)).isTrue();
            model.add(f);
        }
        for (int i = 0; i < 600; i += 3) {
            String name = i % 2 == 0 ? "o" + i : "a_rather_long_object_name_" + i;
            Term f = new Predicate("at", new Symbol(name), new Symbol("room" + (i % 5)));
            assertThat(idx.remove(f)).isTrue();
            model.remove(f);
        }
        for (Term f : model) {
            assertThat(idx.contains(f)).as("contains %s", f).isTrue();
        }
        assertThat(idx.contains(new Predicate("at", new Symbol("a_rather_long_object_name_3"), new Symbol("room3")))).isFalse();
        assertThat(new ArrayList<>(idx.all())).containsExactlyElementsOf(model);
        assertThat(new ArrayList<>(idx.cloneIndex().all())).containsExactlyElementsOf(model);
    }

    @Test
    void byteKeysTellCollidingFactsApart() {
        Term aa = new Predicate("p", new Symbol("Aa"), new Symbol("x"));
        Term bb = new Predicate("p", new Symbol("BB"), new Symbol("x"));
        assertThat(aa.hashCode()).isEqualTo(bb.hashCode());
        assertThat(FactKey.encode(aa.getArgs())).isNotEqualTo(FactKey.encode(bb.getArgs()));
        assertThat(FactKey.encode(aa.getArgs())).isEqualTo(FactKey.encode(new Predicate("p", new Symbol("Aa"), new Symbol("x")).getArgs()));
        // a compound argument is not the same as a symbol with the same text
        Term compound = new Predicate("p", new Term("f", new Symbol("a")), new Symbol("x"));
        Term text = new Predicate("p", new Symbol("f(a)"), new Symbol("x"));
        assertThat(FactKey.encode(compound.getArgs())).isNotEqualTo(FactKey.encode(text.getArgs()));
        FunctorIndex idx = new FunctorIndex("p", 2);
        // keys too long to sit in the table's slot (more than 23 bytes) are compared whole
        Term longAa = new Predicate("p", new Symbol("AaAaAaAaAaAaAaAaAaAaAaAa"), new Symbol("x"));
        Term longBb = new Predicate("p", new Symbol("BBBBBBBBBBBBBBBBBBBBBBBB"), new Symbol("x"));
        assertThat(longAa.hashCode()).isEqualTo(longBb.hashCode());
        assertThat(FactKey.encode(longAa.getArgs()).length).isGreaterThan(FactKey.INLINE);
        assertThat(idx.add(longAa)).isTrue();
        assertThat(idx.contains(longBb)).isFalse();
        assertThat(idx.add(longBb)).isTrue();
        assertThat(idx.add(longAa)).isFalse();
        assertThat(idx.remove(longAa)).isTrue();
        assertThat(idx.contains(longBb)).isTrue();
        assertThat(idx.remove(longBb)).isTrue();
        assertThat(idx.size()).isZero();
        assertThat(idx.add(aa)).isTrue();
        assertThat(idx.contains(bb)).isFalse();
        assertThat(idx.add(bb)).isTrue();
        assertThat(idx.remove(aa)).isTrue();
        assertThat(idx.contains(bb)).isTrue();
        assertThat(idx.contains(aa)).isFalse();
    }

    @Test
    void aProbeHashesInOnePassAsFactKeyDoesInTwo() {
        // the ASCII fast path hashes while packing; a fact stored by one path must be found by the other
        List<List<Symbol>> cases = List.of(
                List.of(new Symbol("obj17"), new Symbol("room5")),
                List.of(new Symbol("Aa"), new Symbol("BB"), new Symbol("c")),
                List.of(new Symbol("a"), new Symbol("b"), new Symbol("c"), new Symbol("d")),
                List.of(new Symbol("a-rather-long-name-of-an-object"), new Symbol("x")),
                List.of(new Symbol("é"), new Symbol("b")),
                List.of(new Symbol("")),
                List.of());
        for (List<Symbol> args : cases) {
            FactKey.Probe p = new FactKey.Probe(args);
            assertThat(p.hash).as("%s", args).isEqualTo(FactKey.hash(args));
            for (int i = 0; i < args.size(); i++) {
                assertThat(p.argHash(i, args)).as("%s arg %d", args, i).isEqualTo(FactKey.argHash(args.get(i)));
            }
        }
    }
}
