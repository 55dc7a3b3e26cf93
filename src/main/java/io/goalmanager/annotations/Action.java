package io.goalmanager.annotations;

import java.lang.annotation.Documented;
import java.lang.annotation.ElementType;
import java.lang.annotation.Retention;
import java.lang.annotation.RetentionPolicy;
import java.lang.annotation.Target;

/**
 * Marks a method of a component as an action primitive available to the Goal Manager. Its
 * parameters are the action's roles, named after the Java parameters (compile with
 * {@code javac -parameters}); a first parameter named {@code actor} receives the actor.
 */
@Documented
@Retention(RetentionPolicy.RUNTIME)
@Target(ElementType.METHOD)
public @interface Action {
}
