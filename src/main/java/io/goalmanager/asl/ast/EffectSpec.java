package io.goalmanager.asl.ast;

import io.goalmanager.annotations.EffectType;
import io.goalmanager.fol.Predicate;

/**
 * An effect: {@code success : at(?actor,?to);}. A {@code not(p)} predicate retracts {@code p}.
 *
 * @param sideEffect true when the effect is not a post-condition (it does not make the action a
 *                   candidate for a goal): the {@code sideEffect} list of {@code @Effect}
 */
public record EffectSpec(EffectType type, Predicate predicate, Observability observability, boolean sideEffect) {
}
