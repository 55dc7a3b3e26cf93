package io.goalmanager.annotations;

import java.lang.annotation.Documented;
import java.lang.annotation.ElementType;
import java.lang.annotation.Repeatable;
import java.lang.annotation.Retention;
import java.lang.annotation.RetentionPolicy;
import java.lang.annotation.Target;

/**
 * Effects of an action: the predicates of {@link #effects()} are asserted ({@code not(p)}
 * retracts {@code p}) when {@link #type()} says. Those in {@link #observable()} must be observed
 * before they are asserted (else the action fails with FAIL_POSTCONDITIONS); those in
 * {@link #sideEffect()} are not post-conditions and do not make the action a candidate for a goal.
 */
@Documented
@Retention(RetentionPolicy.RUNTIME)
@Target(ElementType.METHOD)
@Repeatable(Effects.class)
public @interface Effect {
    String[] effects();

    EffectType type() default EffectType.SUCCESS;

    String[] observable() default {};

    String[] sideEffect() default {};
}
