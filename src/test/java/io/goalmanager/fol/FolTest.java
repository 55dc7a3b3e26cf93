package io.goalmanager.fol;

import org.junit.jupiter.api.Test;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

class FolTest {

    @Test
    void parsesTermsVariablesTypesAndNumbers() {
        Symbol s = Fol.parse("on(table, ?obj:physobj)");
        assertThat(s).isInstanceOf(Predicate.class);
        Term t = (Term) s;
        assertThat(t.getName()).isEqualTo("on");
        assertThat(t.getArgs()).containsExactly(new Symbol("table"), new Variable("?obj", "physobj"));
        assertThat(Fol.parse("!x")).isEqualTo(new Variable("!x"));
        assertThat(Fol.parse("X")).isEqualTo(new Variable("X"));
        assertThat(Fol.parse("cup:physobj")).isEqualTo(new Symbol("cup", "physobj"));
        assertThat(Fol.parse("-2.5")).isEqualTo(new Symbol("-2.5"));
        assertThat(Fol.parse("3l")).isEqualTo(new Symbol("3"));
        assertThat(Fol.parse("\"hello world\"")).isEqualTo(new Symbol("hello world"));
        assertThat(Fol.parse("~broken(x)")).isEqualTo(new Predicate("not", new Predicate("broken", new Symbol("x"))));
        assertThat(Predicate.parse("flying")).isEqualTo(new Predicate("flying"));
        assertThat(Predicate.parse("p()").size()).isZero();
    }

    @Test
    void canonicalTextHasNoSpacesAndReadsBack() {
        assertThat(Fol.parse("on( table , mug )").toString()).isEqualTo("on(table,mug)");
        assertThat(Fol.parse("not(at( ?x , f(a, 3.0)))").toString()).isEqualTo("not(at(?x,f(a,3.0)))");
        String[] texts = {"on(table,mug)", "said(\"hello world\")", "name(\"A\")", "x(\"_y\")", "p()",
                "\"odd name\"(a)", "at(cup:physobj,?l)", "n(-2)"};
        for (String text : texts) {
            Symbol parsed = Fol.parse(text);
            assertThat(parsed.toString()).as(text).isEqualTo(text);
            assertThat(Fol.parse(parsed.toString())).as(text).isEqualTo(parsed);
        }
        // a constant spelled like a Prolog variable prints quoted, so it does not come back a variable
        assertThat(new Symbol("A").toString()).isEqualTo("\"A\"");
        assertThat(Fol.parse(new Symbol("A").toString())).isEqualTo(new Symbol("A"));
    }

    @Test
    void badTextThrowsWithTheColumn() {
        assertThatThrownBy(() -> Fol.parse("on(table,"))
                .isInstanceOfSatisfying(FolParseException.class, e -> assertThat(e.getColumn()).isEqualTo(10));
        assertThatThrownBy(() -> Fol.parse("on(table mug)"))
                .isInstanceOfSatisfying(FolParseException.class, e -> {
                    assertThat(e.getColumn()).isEqualTo(10);
                    assertThat(e.getProblem()).contains("expected ',' or ')'");
                });
        assertThatThrownBy(() -> Fol.parse("p(\"open"))
                .isInstanceOfSatisfying(FolParseException.class, e -> assertThat(e.getColumn()).isEqualTo(3));
        assertThatThrownBy(() -> Fol.parse("p(a) q"))
                .isInstanceOfSatisfying(FolParseException.class, e -> assertThat(e.getColumn()).isEqualTo(6));
        assertThatThrownBy(() -> Fol.parse("p(12x)")).isInstanceOf(FolParseException.class);
        assertThatThrownBy(() -> Predicate.parse("?x")).isInstanceOf(FolParseException.class);
        assertThatThrownBy(() -> Fol.parse("")).isInstanceOf(FolParseException.class);
    }

    @Test
    void termsAndPredicatesCompareByValue() {
        Term t = new Term("on", new Symbol("a"), new Symbol("b"));
        Predicate p = new Predicate("on", new Symbol("a"), new Symbol("b"));
        assertThat(t).isEqualTo(p).hasSameHashCodeAs(p);
        assertThat(new Symbol("a")).isNotEqualTo(new Variable("a"));
        assertThat(new Symbol("cup", "physobj").untyped()).isEqualTo(new Symbol("cup"));
        assertThat(Predicate.parse("at(cup:physobj,?x:place)").untyped().toString()).isEqualTo("at(cup,?x)");
        assertThatThrownBy(() -> t.getArgs().add(new Symbol("c"))).isInstanceOf(UnsupportedOperationException.class);
    }

    @Test
    void nestingIsBoundedSoThatNoWalkOverATermCanOverflowTheStack() {
        int n = Fol.MAX_DEPTH;
        String deepest = "p(".repeat(n) + "a" + ")".repeat(n);
        assertThat(Fol.parse(deepest).toString()).isEqualTo(deepest);
        assertThatThrownBy(() -> Fol.parse("p(" + deepest + ")"))
                .isInstanceOf(FolParseException.class).hasMessageContaining("nested too deeply");
        assertThatThrownBy(() -> Fol.parse("~".repeat(n + 1) + "a"))
                .isInstanceOf(FolParseException.class).hasMessageContaining("nested too deeply");
        String wide = "p(" + "a,".repeat(100_000) + "a)";
        assertThat(((Term) Fol.parse(wide)).getArgs()).hasSize(100_001);
    }
}
