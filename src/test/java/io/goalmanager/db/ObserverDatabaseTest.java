package io.goalmanager.db;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.fol.Predicate;
import org.junit.jupiter.api.Test;

import static org.assertj.core.api.Assertions.assertThat;

class ObserverDatabaseTest {
    private static final String SCRIPT = String.join("\n",
            "(java.util.List ?r) = lookAt(Term ?t) {",
            "  observes : seen(?x);",
            "  ?r = op:newArrayList();",
            "}",
            "(java.util.List ?r) = lookBetween(Term ?t) {",
            "  observes : near(?x, ?y);",
            "  ?r = op:newArrayList();",
            "}");

    @Test
    void findsTheObserversOfAPredicateByNameAndArity() {
        try (GoalManagerImpl gm = GoalManagerImpl.builder().build()) {
            assertThat(gm.loadScriptText(SCRIPT, "observers.asl").ok()).isTrue();
            ObserverDatabase observers = gm.getActionDatabase().getObservers();
            assertThat(observers.find(Predicate.parse("seen(mug)")))
                    .extracting(o -> o.observer().getName()).containsExactly("lookAt");
            assertThat(observers.canObserve(Predicate.parse("not(seen(mug))"))).isTrue();
            assertThat(observers.canObserve(Predicate.parse("near(mug,cup)"))).isTrue();
            // same name, other arity; an unobserved name
            assertThat(observers.canObserve(Predicate.parse("seen(mug,cup)"))).isFalse();
            assertThat(observers.canObserve(Predicate.parse("near(mug)"))).isFalse();
            assertThat(observers.canObserve(Predicate.parse("heard(mug)"))).isFalse();
        }
    }

    @Test
    void noObserversObserveNothing() {
        try (GoalManagerImpl gm = GoalManagerImpl.builder().build()) {
            assertThat(gm.getActionDatabase().getObservers().find(Predicate.parse("seen(mug)"))).isEmpty();
        }
    }
}
