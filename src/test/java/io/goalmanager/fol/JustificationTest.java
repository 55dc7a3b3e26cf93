package io.goalmanager.fol;

import org.junit.jupiter.api.Test;

import java.util.List;
import java.util.Map;

import static org.assertj.core.api.Assertions.assertThat;

/** Justification: a truth value with its reasons, and its round trip through a fail condition. */
class JustificationTest {
    private static Predicate p(String text) {
        return Fol.parsePredicate(text);
    }

    @Test
    void aFalseJustificationsFailureReasonsAreItsConditionsNegated() {
        Justification j = new Justification(false, List.of(p("open(door)"), p("not(locked(door))")));
        assertThat(j.getValue()).isFalse();
        assertThat(j.getFailedConditions()).containsExactly(p("open(door)"), p("not(locked(door))"));
        assertThat(j.getFailureReason()).containsExactly(p("not(open(door))"), p("locked(door)"));
        assertThat(j.toFailCondition()).isEqualTo(p("and(not(open(door)),locked(door))"));
    }

    @Test
    void aFailConditionBecomesAJustificationAndBack() {
        for (String cond : List.of("not(at(robot,kitchen))", "and(not(a),not(b))", "timeout(walk)",
                "exception(\"java.lang.IllegalStateException\",\"oops\")")) {
            Justification j = Justification.ofFailure(p(cond));
            assertThat(j.getValue()).isFalse();
            assertThat(j.toFailCondition()).as(cond).isEqualTo(p(cond));
        }
        assertThat(Justification.ofFailure(null).toFailCondition()).isNull();
    }

    @Test
    void bindingsApplyToTheFailedConditionsAndAreAskedForByVariable() {
        Variable x = new Variable("X");
        Justification no = new Justification(false, p("on(X,table)"), List.of(Map.of(x, new Symbol("cup"))));
        assertThat(no.getFailedConditions()).containsExactly(p("on(cup,table)"));
        assertThat(no.getBindings(x)).isEmpty();
        Justification yes = new Justification(true, p("on(X,table)"),
                List.of(Map.of(x, new Symbol("cup")), Map.of(x, new Symbol("mug"))));
        assertThat(yes.getFailedConditions()).isEmpty();
        assertThat(yes.getBindings(x)).containsExactly(new Symbol("cup"), new Symbol("mug"));
        assertThat(yes.toFailCondition()).isEqualTo(p("on(X,table)"));
    }

    @Test
    void printsAndComparesByValueAndStep() {
        Justification a = new Justification(true, p("held(cup)"));
        Justification b = new Justification(true, p("held(cup)"));
        assertThat(a).isEqualTo(b).hasSameHashCodeAs(b);
        assertThat(a).hasToString("justification(held(cup),true)");
        assertThat(new Justification(false)).hasToString("justification(false)");
        b.setStep(p("grasp(cup)"));
        assertThat(b.getStep()).isEqualTo(p("grasp(cup)"));
        assertThat(a).isNotEqualTo(b);
    }
}
