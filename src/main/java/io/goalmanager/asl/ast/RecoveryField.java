package io.goalmanager.asl.ast;

import java.util.List;

/** One field of a {@code recovery : { name : {v1, v2} }} block, kept with the entry. */
public record RecoveryField(String name, List<Expr> values) {
    public RecoveryField {
        values = List.copyOf(values);
    }
}
