package io.goalmanager.asl.ast;

import io.goalmanager.annotations.ConditionType;

import java.util.List;

/**
 * One clause of an action's conditions in conjunctive normal form: it holds when one of its
 * options holds (an {@code or : {...}} block has several, a plain {@code pre : p;} one).
 */
public record ConditionClause(ConditionType kind, List<ConditionAtom> options) {
    public ConditionClause {
        options = List.copyOf(options);
        if (options.isEmpty()) {
            throw new IllegalArgumentException("a condition clause needs at least one predicate");
        }
    }
}
