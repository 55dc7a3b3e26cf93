package io.goalmanager.asl.ast;

import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;

import java.util.List;

/** Expressions of ASL: values, calls, async/join, and the boolean operators of conditions. */
public sealed interface Expr permits Expr.Literal, Expr.Text, Expr.Var, Expr.TermValue, Expr.Call,
        Expr.Async, Expr.Join, Expr.Not, Expr.And, Expr.Or {

    /**
     * A constant: Integer, Long, Float, Double, Boolean, or a {@link Symbol} for a bare name
     * ({@code mug}, {@code cup:physobj}, {@code java.lang.Integer}, {@code FAIL}).
     */
    record Literal(Object value) implements Expr {
    }

    /** A string literal as written between the quotes (escapes kept); interpolated when evaluated. */
    record Text(String raw) implements Expr {
    }

    /** A variable reference: {@code ?role} or {@code !local}. */
    record Var(String name) implements Expr {
    }

    /** A predicate value such as {@code goal(mostRecent)} or {@code on(?x,table)}; variables are substituted when evaluated. */
    record TermValue(Term term) implements Expr {
    }

    /** A call {@code [actor.]kind:name(args)}. {@code actor} is null when the call has no prefix. */
    record Call(CallKind kind, Expr actor, String name, List<Expr> args, Pos pos) implements Expr {
        public Call {
            args = List.copyOf(args);
        }
    }

    /** {@code async { ... }}: evaluates to the Long id of the asynchronous block. */
    record Async(Block body, Pos pos) implements Expr {
    }

    /** {@code join(id[, timeoutMillis])}: evaluates to the ActionStatus of the block. */
    record Join(Expr id, Expr timeout, Pos pos) implements Expr {
    }

    /** {@code ~e}. */
    record Not(Expr operand) implements Expr {
    }

    /** {@code a && b && ...}, short-circuit. */
    record And(List<Expr> operands) implements Expr {
        public And {
            operands = List.copyOf(operands);
        }
    }

    /** {@code a || b || ...}, short-circuit. */
    record Or(List<Expr> operands) implements Expr {
        public Or {
            operands = List.copyOf(operands);
        }
    }

    /** Canonical literal of a bare name. */
    static Literal name(String name) {
        return new Literal(new Symbol(name));
    }
}
