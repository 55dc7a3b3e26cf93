package io.goalmanager.fol;

import org.junit.jupiter.api.Test;

import java.util.HashMap;
import java.util.Map;

import static org.assertj.core.api.Assertions.assertThat;

class UnifierTest {
    private static Symbol s(String text) {
        return Fol.parse(text);
    }

    @Test
    void unifiesBothWays() {
        Map<Variable, Symbol> b = Unifier.unify(s("on(?x,table)"), s("on(mug,?y)"));
        assertThat(b).containsEntry(new Variable("?x"), new Symbol("mug")).containsEntry(new Variable("?y"), new Symbol("table"));
        assertThat(Unifier.unify(s("on(?x,?x)"), s("on(a,b)"))).isNull();
        assertThat(Unifier.unify(s("on(a)"), s("on(a,b)"))).isNull();
        assertThat(Unifier.unify(s("f(a)"), s("a"))).isNull();
        assertThat(Unifier.unify(s("on(a,b)"), s("on(a,b)"))).isEmpty();
    }

    @Test
    void typesAreCompatibleWhenOneSideHasNoneOrBothAgree() {
        assertThat(Unifier.unify(s("cup:physobj"), s("cup"))).isNotNull();
        assertThat(Unifier.unify(s("cup:physobj"), s("cup:place"))).isNull();
        assertThat(Unifier.unify(s("at(?x:physobj)"), s("at(cup:physobj)"))).isNotNull();
        assertThat(Unifier.unify(s("at(?x:physobj)"), s("at(cup)"))).isNotNull();
        assertThat(Unifier.unify(s("at(?x:physobj)"), s("at(kitchen:place)"))).isNull();
    }

    @Test
    void occursCheckRefusesCyclicBindings() {
        assertThat(Unifier.unify(s("?x"), s("f(?x)"))).isNull();
        assertThat(Unifier.unify(s("p(?x,?y)"), s("p(?y,f(?x))"))).isNull();
        assertThat(Unifier.unify(s("p(?x,?y)"), s("p(?y,f(?z))"))).isNotNull();
    }

    @Test
    void resolveFollowsChains() {
        Map<Variable, Symbol> b = new HashMap<>();
        assertThat(Unifier.unify(s("p(?x,?y,?z)"), s("p(?y,?z,g(a))"), b)).isTrue();
        assertThat(Unifier.resolve(s("q(?x,?y)"), b)).isEqualTo(s("q(g(a),g(a))"));
        assertThat(Unifier.resolve(s("q(?w)"), b)).isEqualTo(s("q(?w)"));
    }

    @Test
    void instanceOfIsOneWay() {
        assertThat(Unifier.isInstanceOf(s("on(table,mug)"), s("on(table,?x)"))).isTrue();
        assertThat(Unifier.isInstanceOf(s("on(table,?x)"), s("on(table,mug)"))).isFalse();
        assertThat(Unifier.isInstanceOf(s("on(a,b)"), s("on(?x,?x)"))).isFalse();
        assertThat(Unifier.isInstanceOf(s("on(a,a)"), s("on(?x,?x)"))).isTrue();
        assertThat(Unifier.isInstanceOf(s("on(?y,?z)"), s("on(?x,?x)"))).isFalse();
    }
}
