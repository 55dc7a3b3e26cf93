package io.goalmanager.asl.ast;

import io.goalmanager.fol.Predicate;

/** One predicate of a condition clause with the way it is checked. */
public record ConditionAtom(Predicate predicate, Observability observability) {
}
