package io.goalmanager.asl.ast;

import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;

import java.util.List;

/**
 * Expressions of ASL: values, calls, async/join, and the boolean operators of conditions.
 *
 * <p>Code that handles every kind of expression implements {@link Visitor}: a new kind of
 * expression adds a method there, and every consumer that does not handle it stops compiling.
 */
public sealed interface Expr permits Expr.Literal, Expr.Text, Expr.Var, Expr.TermValue, Expr.Call,
        Expr.Async, Expr.Join, Expr.Not, Expr.And, Expr.Or {

    /** Calls the method of {@code visitor} for this kind of expression. */
    <R> R accept(Visitor<R> visitor);

    /**
     * One method per kind of expression, none with a default: a consumer that implements this
     * interface handles every expression the language has.
     *
     * @param <R> what a visit gives
     */
    interface Visitor<R> {
        R visitLiteral(Literal e);

        R visitText(Text e);

        R visitVar(Var e);

        R visitTermValue(TermValue e);

        R visitCall(Call e);

        R visitAsync(Async e);

        R visitJoin(Join e);

        R visitNot(Not e);

        R visitAnd(And e);

        R visitOr(Or e);
    }

    /**
     * A constant: Integer, Long, Float, Double, Boolean, or a {@link Symbol} for a bare name
     * ({@code mug}, {@code cup:physobj}, {@code java.lang.Integer}, {@code FAIL}).
     */
    record Literal(Object value) implements Expr {
        @Override
        public <R> R accept(Visitor<R> visitor) {
            return visitor.visitLiteral(this);
        }
    }

    /** A string literal as written between the quotes (escapes kept); interpolated when evaluated. */
    record Text(String raw) implements Expr {
        @Override
        public <R> R accept(Visitor<R> visitor) {
            return visitor.visitText(this);
        }
    }

    /** A variable reference: {@code ?role} or {@code !local}. */
    record Var(String name) implements Expr {
        @Override
        public <R> R accept(Visitor<R> visitor) {
            return visitor.visitVar(this);
        }
    }

    /** A predicate value such as {@code goal(mostRecent)} or {@code on(?x,table)}; variables are substituted when evaluated. */
    record TermValue(Term term) implements Expr {
        @Override
        public <R> R accept(Visitor<R> visitor) {
            return visitor.visitTermValue(this);
        }
    }

    /** A call {@code [actor.]kind:name(args)}. {@code actor} is null when the call has no prefix. */
    record Call(CallKind kind, Expr actor, String name, List<Expr> args, Pos pos) implements Expr {
        public Call {
            args = List.copyOf(args);
        }

        @Override
        public <R> R accept(Visitor<R> visitor) {
            return visitor.visitCall(this);
        }
    }

    /** {@code async { ... }}: evaluates to the Long id of the asynchronous block. */
    record Async(Block body, Pos pos) implements Expr {
        @Override
        public <R> R accept(Visitor<R> visitor) {
            return visitor.visitAsync(this);
        }
    }

    /** {@code join(id[, timeoutMillis])}: evaluates to the ActionStatus of the block. */
    record Join(Expr id, Expr timeout, Pos pos) implements Expr {
        @Override
        public <R> R accept(Visitor<R> visitor) {
            return visitor.visitJoin(this);
        }
    }

    /** {@code ~e}. */
    record Not(Expr operand) implements Expr {
        @Override
        public <R> R accept(Visitor<R> visitor) {
            return visitor.visitNot(this);
        }
    }

    /** {@code a && b && ...}, short-circuit. */
    record And(List<Expr> operands) implements Expr {
        public And {
            operands = List.copyOf(operands);
        }

        @Override
        public <R> R accept(Visitor<R> visitor) {
            return visitor.visitAnd(this);
        }
    }

    /** {@code a || b || ...}, short-circuit. */
    record Or(List<Expr> operands) implements Expr {
        public Or {
            operands = List.copyOf(operands);
        }

        @Override
        public <R> R accept(Visitor<R> visitor) {
            return visitor.visitOr(this);
        }
    }

    /** Canonical literal of a bare name. */
    static Literal name(String name) {
        return new Literal(new Symbol(name));
    }
}
