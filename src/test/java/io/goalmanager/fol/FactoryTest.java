package io.goalmanager.fol;

import org.junit.jupiter.api.Test;

import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

/** Factory: DIARC's FOL factory methods, reading text as the rest of the Goal Manager does. */
class FactoryTest {
    @Test
    void predicatesFromTextAndFromParts() {
        assertThat(Factory.createPredicate("at(robot:agent,X)"))
                .isEqualTo(new Predicate("at", new Symbol("robot", "agent"), new Variable("X")));
        assertThat(Factory.createPredicate("ready")).isEqualTo(new Predicate("ready"));
        assertThat(Factory.createPredicate("on", "a", "B", "c:t"))
                .isEqualTo(new Predicate("on", new Symbol("a"), new Variable("B"), new Symbol("c", "t")));
        assertThat(Factory.createPredicate("on", new Symbol("a"))).isEqualTo(new Predicate("on", new Symbol("a")));
        assertThat(Factory.createPredicate("on", List.of(new Symbol("a")))).isEqualTo(new Predicate("on", new Symbol("a")));
        assertThatThrownBy(() -> Factory.createPredicate("on(a,")).isInstanceOf(IllegalArgumentException.class)
                .hasMessageStartingWith("'on(a,' is not a predicate");
    }

    @Test
    void negationTakesAwayANotOrAddsOne() {
        Predicate on = Factory.createPredicate("on(a,b)");
        assertThat(Factory.createNegatedPredicate(on)).isEqualTo(new Predicate("not", on));
        assertThat(Factory.createNegatedPredicate(Factory.createNegatedPredicate(on))).isEqualTo(on);
        assertThat(Factory.createNegatedPredicate("on", new Symbol("a"), new Symbol("b"))).isEqualTo(new Predicate("not", on));
    }

    @Test
    void symbolsVariablesAndWhicheverTheTextIs() {
        assertThat(Factory.createSymbol("cup:physobj")).isEqualTo(new Symbol("cup", "physobj"));
        assertThat(Factory.createSymbol("\"a:b c\"")).isEqualTo(new Symbol("a:b c"));
        assertThat(Factory.createSymbol("12:30:05")).isEqualTo(new Symbol("12:30:05"));
        assertThat(Factory.createSymbol("")).isNull();
        assertThat(Factory.createVariable("?x:location")).isEqualTo(new Variable("?x", "location"));
        assertThatThrownBy(() -> Factory.createVariable("cup")).isInstanceOf(IllegalArgumentException.class);
        assertThat(Factory.createFOL("on(a,b)")).isEqualTo(Factory.createPredicate("on(a,b)"));
        assertThat(Factory.createFOL("!mine")).isEqualTo(new Variable("!mine"));
        assertThat(Factory.createFOL("cup")).isEqualTo(new Symbol("cup"));
        assertThat(Factory.createFOL(null)).isNull();
    }
}
