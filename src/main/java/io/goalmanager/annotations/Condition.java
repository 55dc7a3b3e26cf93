package io.goalmanager.annotations;

import java.lang.annotation.Documented;
import java.lang.annotation.ElementType;
import java.lang.annotation.Repeatable;
import java.lang.annotation.Retention;
import java.lang.annotation.RetentionPolicy;
import java.lang.annotation.Target;

/**
 * One clause of an action's conditions in conjunctive normal form: at least one of
 * {@link #condition()} must hold (disjunction); every {@code @Condition} must hold (conjunction).
 * Predicates listed in {@link #observable()} are only observed, those in {@link #inferable()} only
 * inferred from the belief; the others are observed when an observer exists, else inferred.
 */
@Documented
@Retention(RetentionPolicy.RUNTIME)
@Target(ElementType.METHOD)
@Repeatable(Conditions.class)
public @interface Condition {
    String[] condition();

    ConditionType type() default ConditionType.PRE;

    String[] observable() default {};

    String[] inferable() default {};
}
