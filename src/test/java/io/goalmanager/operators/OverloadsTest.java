package io.goalmanager.operators;

import org.junit.jupiter.api.Test;

import java.lang.reflect.Method;
import java.util.ArrayList;
import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;

class OverloadsTest {

    @Test
    void boxedArgumentsPickTheMostSpecificPrimitiveOverload() {
        Method m = Overloads.choose(Overloads.methods(Math.class, "max", true), new Object[] {3, 9});
        assertThat(m.getParameterTypes()).containsExactly(int.class, int.class);
        m = Overloads.choose(Overloads.methods(Math.class, "max", true), new Object[] {3L, 9});
        assertThat(m.getParameterTypes()).containsExactly(long.class, long.class);
        m = Overloads.choose(Overloads.methods(Math.class, "max", true), new Object[] {3.5, 9});
        assertThat(m.getParameterTypes()).containsExactly(double.class, double.class);
    }

    @Test
    void aScriptNumberIsAnIntLiteralSoRemoveTakesTheIndex() {
        // as list.remove(0) in Java source: remove(int) applies without boxing, remove(Object) only with it
        Method m = Overloads.choose(Overloads.methods(ArrayList.class, "remove", false), new Object[] {Integer.valueOf(1)});
        assertThat(m.getParameterTypes()).containsExactly(int.class);
        m = Overloads.choose(Overloads.methods(ArrayList.class, "remove", false), new Object[] {"b"});
        assertThat(m.getParameterTypes()).containsExactly(Object.class);
    }

    @Test
    void anIntWidensBeforeItBoxes() {
        // StringBuilder.append(int) over append(Object), as for a literal
        Method m = Overloads.choose(Overloads.methods(StringBuilder.class, "append", false), new Object[] {7});
        assertThat(m.getParameterTypes()).containsExactly(int.class);
    }

    @Test
    void theMostSpecificReferenceTypeWins() {
        Method m = Overloads.choose(Overloads.methods(StringBuilder.class, "append", false), new Object[] {"cd"});
        assertThat(m.getParameterTypes()).containsExactly(String.class);
    }

    @Test
    void varargsAreArrangedIntoTheirArray() {
        Method m = Overloads.choose(Overloads.methods(String.class, "format", true), new Object[] {"%s-%s", "a", "b"});
        assertThat(m.isVarArgs()).isTrue();
        Object[] args = Overloads.arrange(m.getParameterTypes(), true, new Object[] {"%s-%s", "a", "b"});
        assertThat(args).hasSize(2);
        assertThat((Object[]) args[1]).containsExactly("a", "b");
    }

    @Test
    void methodsOfPrivateClassesAreCalledThroughTheirPublicInterface() throws Exception {
        List<String> immutable = List.of("x", "y");
        Method m = Overloads.choose(Overloads.methods(immutable.getClass(), "size", false), new Object[0]);
        assertThat(m.invoke(immutable)).isEqualTo(2);
    }

    @Test
    void noApplicableOverloadGivesNull() {
        assertThat(Overloads.choose(Overloads.methods(Math.class, "max", true), new Object[] {"a", "b"})).isNull();
    }
}
