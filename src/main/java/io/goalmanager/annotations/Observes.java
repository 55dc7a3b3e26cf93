package io.goalmanager.annotations;

import java.lang.annotation.Documented;
import java.lang.annotation.ElementType;
import java.lang.annotation.Retention;
import java.lang.annotation.RetentionPolicy;
import java.lang.annotation.Target;

/**
 * Marks an observer: a method {@code List<Map<Variable, Symbol>> name(Term t)} that observes
 * whether the given predicate holds. An empty list means it does not; each map is one solution
 * binding the predicate's free variables. The values are the predicates it can observe.
 */
@Documented
@Retention(RetentionPolicy.RUNTIME)
@Target(ElementType.METHOD)
public @interface Observes {
    String[] value();
}
