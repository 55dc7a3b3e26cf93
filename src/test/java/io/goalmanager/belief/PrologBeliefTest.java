package io.goalmanager.belief;

import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.stream.Collectors;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

class PrologBeliefTest {
    private static final String ROOMS = "reachable(X) :- connected(hallway,X).\n"
            + "reachable(X) :- connected(hallway,Y), connected(Y,X).\n";

    private final PrologBelief belief = new PrologBelief();

    @AfterEach
    void close() {
        belief.close();
    }

    private static Predicate p(String text) {
        return Predicate.parse(text);
    }

    /** The values one variable takes over all solutions, in solution order. */
    private static List<String> values(List<Map<Variable, Symbol>> solutions, String var) {
        return solutions.stream().map(m -> String.valueOf(m.get(new Variable(var)))).collect(Collectors.toList());
    }

    private void assertAll(String... facts) {
        for (String f : facts) {
            assertThat(belief.assertFact(p(f))).as("assert %s", f).isTrue();
        }
    }

    // ------------------------------------------------------------ conversions

    @Test
    void numbersComeBackWithTheirCanonicalText() {
        assertAll("n(3)", "n(3.0)", "n(-2)", "n(007)", "n(1e3)");
        assertThat(values(belief.query(p("n(?x)")), "?x")).containsExactly("3", "3.0", "-2", "7", "1000.0");
        // 007 and 7 are the same number, as Prolog reads them
        assertThat(belief.holds(p("n(7)"))).isTrue();
        assertThat(belief.assertFact(p("n(7)"))).isFalse();
        // and through Prolog too: arithmetic sees numbers, not atoms
        belief.loadTheory("bigger(X) :- n(X), X > 2.", "t.pl");
        assertThat(values(belief.query(p("bigger(?x)")), "?x")).containsExactly("3", "3.0", "7", "1000.0");
        List<Map<Variable, Symbol>> sum = belief.query(new Predicate("is", new Variable("?s"),
                new Predicate("+", new Symbol("2"), new Symbol("1.5"))));
        assertThat(values(sum, "?s")).containsExactly("3.5");
    }

    @Test
    void constantsAreAtomsWhateverTheirCaseOrSpaces() {
        belief.assertFact(new Predicate("name", new Symbol("A")));
        belief.assertFact(new Predicate("said", new Symbol("hello world")));
        belief.loadTheory("named(X) :- name(X).\nquoted(Y) :- said(Y).", "t.pl");
        assertThat(belief.query(p("named(?n)"))).containsExactly(Map.of(new Variable("?n"), new Symbol("A")));
        assertThat(belief.query(p("quoted(?s)"))).containsExactly(Map.of(new Variable("?s"), new Symbol("hello world")));
        // 'A' quoted in Prolog text is the same constant
        belief.loadTheory("name('B').", "t2.pl");
        assertThat(values(belief.query(p("name(?n)")), "?n")).containsExactly("\"A\"", "\"B\"");
    }

    @Test
    void semanticTypesAreIgnored() {
        assertThat(belief.assertFact(p("at(cup:physobj,kitchen:location)"))).isTrue();
        assertThat(belief.assertFact(p("at(cup,kitchen)"))).as("same fact without types").isFalse();
        assertThat(belief.facts()).containsExactly(p("at(cup,kitchen)"));
        Variable typed = new Variable("?x", "physobj");
        List<Map<Variable, Symbol>> out = belief.query(new Predicate("at", typed, new Symbol("kitchen")));
        // the key is the caller's own (typed) variable
        assertThat(out).containsExactly(Map.of(typed, new Symbol("cup")));
        assertThat(belief.retractFact(p("at(cup:other,kitchen)"))).isTrue();
        assertThat(belief.size()).isZero();
    }

    @Test
    void nullaryPredicatesAreAtoms() {
        assertThat(belief.assertFact(p("raining()"))).isTrue();
        assertThat(belief.holds(p("raining"))).isTrue();
        assertThat(belief.holds(p("not(raining)"))).isFalse();
        assertThat(belief.holds(p("~snowing"))).isTrue();
        belief.loadTheory("wet :- raining.\nsunny.", "t.pl");
        assertThat(belief.holds(p("wet()"))).isTrue();
        // a ground atom in Prolog text is a store fact, given back as a nullary predicate
        assertThat(belief.facts()).contains(new Predicate("sunny"));
        // in argument position an atom answer is a plain symbol
        belief.assertFact(p("weather(raining())"));
        assertThat(belief.query(p("weather(?w)"))).containsExactly(Map.of(new Variable("?w"), new Symbol("raining")));
    }

    @Test
    void compoundTermsNestBothWays() {
        belief.assertFact(p("holds(robot, box(red, size(3)))"));
        belief.loadTheory("contains(R, C) :- holds(R, box(C, _)).", "t.pl");
        assertThat(belief.query(p("holds(robot, box(?c, size(?n)))")))
                .containsExactly(Map.of(new Variable("?c"), new Symbol("red"), new Variable("?n"), new Symbol("3")));
        assertThat(belief.query(p("holds(robot, ?what)")))
                .containsExactly(Map.of(new Variable("?what"), p("box(red,size(3))")));
        assertThat(belief.query(p("contains(robot, ?c)"))).containsExactly(Map.of(new Variable("?c"), new Symbol("red")));
    }

    // ------------------------------------------------------------ queries

    @Test
    void queriesGiveEverySolutionWithBindingsOfEachVariableStyle() {
        assertAll("on(a,table)", "on(b,a)", "on(c,table)", "color(a,red)");
        assertThat(values(belief.query(p("on(?x,table)")), "?x")).containsExactly("a", "c");
        assertThat(values(belief.query(p("on(!y,table)")), "!y")).containsExactly("a", "c");
        assertThat(values(belief.query(p("on(X,table)")), "X")).containsExactly("a", "c");
        List<Map<Variable, Symbol>> all = belief.query(p("on(?x,?y)"));
        assertThat(all).hasSize(3).contains(Map.of(new Variable("?x"), new Symbol("b"), new Variable("?y"), new Symbol("a")));
        // a shared variable must take one value
        belief.assertFact(p("same(a,a)"));
        belief.assertFact(p("same(a,b)"));
        assertThat(belief.query(p("same(?x,?x)"))).containsExactly(Map.of(new Variable("?x"), new Symbol("a")));
        // anonymous variables match anything and are not reported
        assertThat(belief.query(p("on(_,table)"))).containsExactly(Map.of(), Map.of());
        // ground: one empty map when it holds, none when not
        assertThat(belief.query(p("on(a,table)"))).containsExactly(Map.of());
        assertThat(belief.query(p("on(a,floor)"))).isEmpty();
        assertThat(belief.query(p("unknown(?x)"))).isEmpty();
        assertThat(belief.holds(p("on(?x,a)"))).isTrue();
    }

    @Test
    void rulesReachTheStoreFacts() {
        assertAll("connected(hallway,kitchen)", "connected(hallway,lab)", "connected(lab,office)",
                "connected(office,roof)");
        belief.loadTheory(ROOMS, "rooms.pl");
        assertThat(values(belief.query(p("reachable(?r)")), "?r")).containsExactly("kitchen", "lab", "office");
        assertThat(belief.holds(p("reachable(office)"))).isTrue();
        assertThat(belief.holds(p("reachable(roof)"))).isFalse();
        // facts asserted after the rules are seen by them, retracted ones are not
        belief.assertFact(p("connected(hallway,roof)"));
        assertThat(belief.holds(p("reachable(roof)"))).isTrue();
        belief.retractFact(p("connected(hallway,lab)"));
        assertThat(values(belief.query(p("reachable(?r)")), "?r")).containsExactly("kitchen", "roof");
        // a functor with store facts and rules gives the facts first
        belief.assertFact(p("reachable(moon)"));
        assertThat(values(belief.query(p("reachable(?r)")), "?r")).containsExactly("moon", "kitchen", "roof");
    }

    @Test
    void prologBuiltinsPassThrough() {
        assertThat(values(belief.query(p("atom_length(hello, ?n)")), "?n")).containsExactly("5");
        assertAll("item(a)", "item(b)");
        belief.loadTheory("items(L) :- findall(X, item(X), L).\ncount_items(N) :- items(L), length(L, N).", "t.pl");
        assertThat(values(belief.query(p("count_items(?n)")), "?n")).containsExactly("2");
        assertThatThrownBy(() -> belief.query(p("assert(item(c))")))
                .isInstanceOf(BeliefException.class).hasMessageContaining("assert/1");
        assertThatThrownBy(() -> belief.query(new Predicate("is", new Variable("?x"),
                new Predicate("+", new Symbol("a"), new Symbol("1")))))
                .isInstanceOf(BeliefException.class).hasMessageContaining("Prolog error");
    }

    @Test
    void negationAsFailureOnStoreAndRules() {
        assertAll("at(mug,kitchen)", "connected(hallway,kitchen)");
        belief.loadTheory(ROOMS, "rooms.pl");
        assertThat(belief.query(p("not(at(mug,kitchen))"))).isEmpty();
        assertThat(belief.query(p("not(at(mug,lab))"))).containsExactly(Map.of());
        assertThat(belief.holds(p("not(at(?x,lab))"))).isTrue();
        assertThat(belief.holds(p("not(at(?x,kitchen))"))).isFalse();
        assertThat(belief.holds(p("~reachable(kitchen)"))).isFalse();
        assertThat(belief.holds(p("not(reachable(lab))"))).isTrue();
        assertThat(belief.holds(p("not(not(at(mug,kitchen)))"))).isTrue();
        belief.loadTheory("free(R) :- connected(hallway,R), \\+ at(_, R).\nempty(R) :- connected(hallway,R), not(at(_, R)).",
                "neg.pl");
        assertThat(belief.query(p("free(?r)"))).isEmpty();
        belief.assertFact(p("connected(hallway,lab)"));
        assertThat(values(belief.query(p("free(?r)")), "?r")).containsExactly("lab");
        assertThat(values(belief.query(p("empty(?r)")), "?r")).containsExactly("lab");
    }

    // ------------------------------------------------------------ changes

    @Test
    void retractWithAPatternRemovesEveryMatchingFact() {
        assertAll("at(a,kitchen)", "at(b,kitchen)", "at(c,lab)", "on(a,table)");
        assertThat(belief.retractMatching(p("at(?x,kitchen)"))).containsExactly(p("at(a,kitchen)"), p("at(b,kitchen)"));
        assertThat(belief.facts()).containsExactly(p("at(c,lab)"), p("on(a,table)"));
        assertThat(belief.retractFact(p("at(?x,kitchen)"))).isFalse();
        assertThat(belief.retractFact(p("at(c,lab)"))).isTrue();
        assertThat(belief.retractFact(p("at(c,lab)"))).isFalse();
        assertThat(belief.size()).isEqualTo(1);
    }

    @Test
    void nonGroundFactsAreUniversallyQuantifiedClauses() {
        assertThat(belief.assertFact(p("likes(?x,?x)"))).isTrue();
        assertThat(belief.assertFact(p("likes(?y,?y)"))).as("the same clause").isFalse();
        belief.assertFact(p("likes(bob,cake)"));
        assertThat(values(belief.query(p("likes(bob,?w)")), "?w")).containsExactly("cake", "bob");
        assertThat(belief.size()).as("only ground facts count").isEqualTo(1);
        assertThat(belief.rules()).hasSize(1);
        // a more specific pattern does not remove the general clause; a general one does
        assertThat(belief.retractFact(p("likes(ann,ann)"))).isFalse();
        assertThat(belief.holds(p("likes(ann,ann)"))).isTrue();
        assertThat(belief.retractMatching(p("likes(?a,?b)"))).hasSize(2);
        assertThat(belief.query(p("likes(bob,?w)"))).isEmpty();
        assertThat(belief.rules()).isEmpty();
    }

    @Test
    void refusesWhatIsNoFact() {
        assertThatThrownBy(() -> belief.assertFact(p("not(at(a,b))"))).isInstanceOf(BeliefException.class);
        assertThatThrownBy(() -> belief.assertFact(p("is(a,b)"))).isInstanceOf(BeliefException.class);
    }

    // ------------------------------------------------------------ loading

    @Test
    void loadsFactsAndRulesFromAFile(@TempDir Path dir) throws IOException {
        Path file = dir.resolve("world.pl");
        Files.writeString(file, "% the map\nconnected(hallway,kitchen).\nconnected(kitchen,pantry).\n" + ROOMS
                + ":- dynamic(visited/1).\n:- op(700, xfx, '===>').\nroute(A ===> B) :- connected(A, B).\n"
                + ":- assertz(visited(hallway)).\n");
        belief.loadProlog(file);
        assertThat(belief.facts()).containsExactly(p("connected(hallway,kitchen)"), p("connected(kitchen,pantry)"),
                p("visited(hallway)"));
        assertThat(values(belief.query(p("reachable(?r)")), "?r")).containsExactly("kitchen", "pantry");
        assertThat(belief.query(new Predicate("route", new Predicate("===>", new Symbol("hallway"), new Variable("?to")))))
                .containsExactly(Map.of(new Variable("?to"), new Symbol("kitchen")));
    }

    @Test
    void badPrologTextNamesSourceAndLineAndLoadsNothing() {
        String text = "ok(1).\nok(2).\nbad(( .\nok(3).\n";
        assertThatThrownBy(() -> belief.loadTheory(text, "broken.pl"))
                .isInstanceOf(BeliefException.class)
                .hasMessageStartingWith("broken.pl:3:");
        assertThat(belief.size()).isZero();
        assertThat(belief.query(p("ok(?x)"))).isEmpty();
        assertThatThrownBy(() -> belief.loadTheory("fine(1).\nX is 3 :- true.\n", "builtin.pl"))
                .isInstanceOf(BeliefException.class).hasMessageStartingWith("builtin.pl:2:");
        assertThatThrownBy(() -> belief.loadTheory("3.\n", "num.pl"))
                .isInstanceOf(BeliefException.class).hasMessageStartingWith("num.pl:1:");
        assertThatThrownBy(() -> belief.loadTheory("p(a).\n:- fail.\n", "dir.pl"))
                .isInstanceOf(BeliefException.class).hasMessageStartingWith("dir.pl:2:");
    }

    @Test
    void loadingTheSameRulesTwiceDoesNotDoubleSolutions() {
        belief.assertFact(p("connected(hallway,kitchen)"));
        belief.loadTheory(ROOMS, "a.pl");
        belief.loadTheory(ROOMS, "a.pl");
        assertThat(belief.query(p("reachable(?r)"))).hasSize(1);
    }

    // ------------------------------------------------------------ copies

    @Test
    void copiesAreIndependentBothWaysIncludingRules() {
        assertAll("connected(hallway,kitchen)", "at(mug,kitchen)");
        belief.loadTheory(ROOMS, "rooms.pl");
        assertThat(belief.holds(p("reachable(kitchen)"))).isTrue(); // the original has an engine now
        PrologBelief copy = belief.copy();
        try {
            copy.assertFact(p("connected(hallway,lab)"));
            copy.retractFact(p("at(mug,kitchen)"));
            copy.loadTheory("reachable(moon).\nfar(X) :- reachable(X), X \\== kitchen.", "copy.pl");
            belief.assertFact(p("at(cup,lab)"));
            belief.loadTheory("near(X) :- connected(hallway,X).", "orig.pl");

            assertThat(copy.facts()).containsExactlyInAnyOrder(p("connected(hallway,kitchen)"),
                    p("connected(hallway,lab)"), p("reachable(moon)"));
            assertThat(belief.facts()).containsExactlyInAnyOrder(p("connected(hallway,kitchen)"),
                    p("at(mug,kitchen)"), p("at(cup,lab)"));
            assertThat(values(copy.query(p("far(?x)")), "?x")).containsExactly("moon", "lab");
            assertThat(copy.holds(p("near(kitchen)"))).isFalse();
            assertThat(belief.holds(p("far(?x)"))).isFalse();
            assertThat(values(belief.query(p("reachable(?r)")), "?r")).containsExactly("kitchen");
            assertThat(values(belief.query(p("near(?r)")), "?r")).containsExactly("kitchen");
        } finally {
            copy.close();
        }
        // the original keeps working after its copy is gone
        assertThat(belief.assertFact(p("at(plate,kitchen)"))).isTrue();
        assertThat(belief.query(p("at(?x,kitchen)"))).hasSize(2);
    }

    @Test
    void copyOfACopyAndNonGroundFactsStayIndependent() {
        assertAll("p(1)", "p(2)");
        belief.assertFact(p("q(?x)"));
        PrologBelief c1 = belief.copy();
        PrologBelief c2 = c1.copy();
        c1.retractFact(p("p(1)"));
        c2.retractFact(p("q(?y)"));
        c2.assertFact(p("p(3)"));
        assertThat(values(belief.query(p("p(?x)")), "?x")).containsExactly("1", "2");
        assertThat(values(c1.query(p("p(?x)")), "?x")).containsExactly("2");
        assertThat(values(c2.query(p("p(?x)")), "?x")).containsExactly("1", "2", "3");
        assertThat(belief.holds(p("q(z)"))).isTrue();
        assertThat(c1.holds(p("q(z)"))).isTrue();
        assertThat(c2.holds(p("q(z)"))).isFalse();
        c1.close();
        c2.close();
    }

    @Test
    void aClosedBeliefRefusesUse() {
        PrologBelief b = new PrologBelief();
        b.close();
        assertThatThrownBy(() -> b.assertFact(p("a(b)"))).isInstanceOf(IllegalStateException.class);
    }

    @Test
    void manyFactsWithRulesAnswerCorrectly() {
        for (int i = 0; i < 20_000; i++) {
            belief.assertFact(new Predicate("at", new Symbol("obj" + i), new Symbol("room" + (i % 100))));
        }
        for (int j = 0; j < 100; j++) {
            belief.assertFact(new Predicate("connected", new Symbol("hallway"), new Symbol("room" + j)));
        }
        belief.loadTheory("findable(O) :- at(O, R), connected(hallway, R).\n", "f.pl");
        assertThat(belief.query(p("at(?o,room42)"))).hasSize(200);
        assertThat(belief.query(p("at(obj4242,?r)"))).containsExactly(Map.of(new Variable("?r"), new Symbol("room42")));
        assertThat(belief.holds(p("findable(obj19999)"))).isTrue();
        belief.retractFact(p("connected(hallway,room99)"));
        assertThat(belief.holds(p("findable(obj19999)"))).isFalse();
        Set<Term> facts = belief.facts();
        assertThat(facts).hasSize(20_099);
    }
}
