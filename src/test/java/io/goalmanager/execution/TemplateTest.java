package io.goalmanager.execution;

import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Variable;
import org.junit.jupiter.api.Test;

import java.util.HashMap;
import java.util.Map;

import static org.assertj.core.api.Assertions.assertThat;

class TemplateTest {
    private static final Map<String, Integer> SLOTS = Map.of("?a", 0, "?b", 1, "?c", 2);

    /** What binding must give: the predicate with each variable whose slot holds a value replaced by it. */
    private static Predicate substituted(Predicate p, Object[] values) {
        Map<Variable, Symbol> b = new HashMap<>();
        for (Variable v : p.getVariables()) {
            Integer s = SLOTS.get(v.getName());
            if (s != null && values[s] != null) {
                b.put(v, (Symbol) values[s]);
                b.put(new Variable(v.getName()), (Symbol) values[s]);
            }
        }
        return p.substitute(b);
    }

    @Test
    void bindingAFlatPredicateReplacesTheBoundVariablesAndKeepsTheRest() {
        Object[] values = {new Symbol("self"), null, new Symbol("kitchen")};
        for (String text : new String[] {"ticked(?a)", "at(?a,?c)", "at(?b,kitchen)", "on(?a,?b,table,?c)",
                "near(?a:robot,?b)", "same(?a,?a)", "p(?z,?a)"}) {
            Predicate p = Predicate.parse(text);
            Predicate bound = new Template(p, SLOTS).bind(values);
            assertThat(bound).as(text).isEqualTo(substituted(p, values));
            assertThat(bound.toString()).as(text).isEqualTo(substituted(p, values).toString());
        }
        assertThat(new Template(Predicate.parse("at(?a,?c)"), SLOTS).bind(values)).hasToString("at(self,kitchen)");
        assertThat(new Template(Predicate.parse("at(?b,?c)"), SLOTS).bind(values)).hasToString("at(?b,kitchen)");
    }

    @Test
    void withNothingBoundTheTemplatesPredicateItselfComesBack() {
        Predicate p = Predicate.parse("at(?a,?b)");
        assertThat(new Template(p, SLOTS).bind(new Object[3])).isSameAs(p);
    }

    @Test
    void nestedPredicatesAreBoundToo() {
        Object[] values = {new Symbol("self"), new Symbol("mug"), null};
        Predicate p = Predicate.parse("holds(?a,on(?b,?c))");
        assertThat(new Template(p, SLOTS).bind(values)).hasToString("holds(self,on(mug,?c))");
    }
}
