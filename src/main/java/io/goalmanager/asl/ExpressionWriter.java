package io.goalmanager.asl;

import io.goalmanager.asl.ast.Expr;
import io.goalmanager.fol.Symbol;

import static io.goalmanager.asl.LiteralWriter.VARIABLE;
import static io.goalmanager.asl.LiteralWriter.ident;
import static io.goalmanager.asl.LiteralWriter.isIdent;
import static io.goalmanager.asl.LiteralWriter.literal;
import static io.goalmanager.asl.LiteralWriter.termValue;
import static io.goalmanager.asl.LiteralWriter.textLiteral;
import static io.goalmanager.asl.LiteralWriter.variable;

/**
 * Expressions as ASL text. The grammar allows different expressions in different places, so there
 * is one visitor per place: a value (argument, default, bound), a condition (if, elseif, while),
 * the right-hand side of an assignment, a statement on its own, an actor prefix. Each handles
 * every kind of expression; one that cannot stand in its place is an
 * {@link IllegalArgumentException}, not text that would load differently.
 */
final class ExpressionWriter {
    private static final Expr.Visitor<String> VALUE = new Value();
    private static final Expr.Visitor<String> CONDITION = new Condition();
    private static final Expr.Visitor<String> RIGHT_HAND_SIDE = new RightHandSide();
    private static final Expr.Visitor<String> ACTOR = new Actor();

    private ExpressionWriter() {
    }

    /** A value: argument, default, bound, right-hand side of a plain assignment. */
    static String value(Expr e) {
        return e.accept(VALUE);
    }

    /** A condition of if/elseif/while: ||, &&, ~, true, false, calls and variables. */
    static String condition(Expr e) {
        return e.accept(CONDITION);
    }

    /** The right-hand side of an assignment or declaration: a call, a join or a value. */
    static String rightHandSide(Expr e) {
        return e.accept(RIGHT_HAND_SIDE);
    }

    /** What can stand alone as a statement besides async: a call or a join. */
    static String statement(Expr e) {
        if (e instanceof Expr.Call || e instanceof Expr.Join) {
            return rightHandSide(e);
        }
        throw new IllegalArgumentException("only a call, async or join can stand alone as a statement: " + e);
    }

    static String call(Expr.Call c) {
        StringBuilder sb = new StringBuilder();
        if (c.actor() != null) {
            sb.append(c.actor().accept(ACTOR)).append('.');
        }
        sb.append(c.kind().keyword()).append(':').append(callName(c.name()));
        if (VARIABLE.matcher(c.name()).matches() && c.args().isEmpty()) {
            return sb.toString(); // goal:!state: the variable holds the whole predicate
        }
        sb.append('(');
        for (int i = 0; i < c.args().size(); i++) {
            sb.append(i > 0 ? ", " : "").append(value(c.args().get(i)));
        }
        return sb.append(')').toString();
    }

    private static String callName(String name) {
        if (isIdent(name) || VARIABLE.matcher(name).matches()) {
            return name;
        }
        switch (name) {
            case "+": case "-": case "*": case "/": case "%": case "++": case "--": case "==": case "!=":
            case "!": case "||": case "&&": case "<": case "<=": case ">": case ">=": case "+=": case "-=":
            case "*=": case "/=":
                return name;
            default:
                throw new IllegalArgumentException("'" + name + "' cannot be written as a call name");
        }
    }

    private static boolean isJunction(Expr e) {
        return e instanceof Expr.Or || e instanceof Expr.And;
    }

    /** Argument, default, bound: variables, strings, predicate values and literals. */
    private static final class Value implements Expr.Visitor<String> {
        @Override
        public String visitVar(Expr.Var e) {
            return variable(e.name(), "variable");
        }

        @Override
        public String visitText(Expr.Text e) {
            return textLiteral(e.raw());
        }

        @Override
        public String visitTermValue(Expr.TermValue e) {
            return termValue(e.term());
        }

        @Override
        public String visitLiteral(Expr.Literal e) {
            return literal(e.value());
        }

        @Override
        public String visitCall(Expr.Call e) {
            throw notAValue(e);
        }

        @Override
        public String visitAsync(Expr.Async e) {
            throw notAValue(e);
        }

        @Override
        public String visitJoin(Expr.Join e) {
            throw notAValue(e);
        }

        @Override
        public String visitNot(Expr.Not e) {
            throw notAValue(e);
        }

        @Override
        public String visitAnd(Expr.And e) {
            throw notAValue(e);
        }

        @Override
        public String visitOr(Expr.Or e) {
            throw notAValue(e);
        }

        private static IllegalArgumentException notAValue(Expr e) {
            return new IllegalArgumentException("not a value (calls cannot be arguments): " + e);
        }
    }

    /** if/elseif/while: the boolean operators over calls, variables, true and false. */
    private static final class Condition implements Expr.Visitor<String> {
        @Override
        public String visitOr(Expr.Or e) {
            StringBuilder sb = new StringBuilder();
            for (Expr o : e.operands()) {
                if (sb.length() > 0) {
                    sb.append(" || ");
                }
                // a nested || keeps its parentheses: the loader reads a || b || c as one flat list
                sb.append(o instanceof Expr.Or ? "(" + condition(o) + ")" : condition(o));
            }
            return sb.toString();
        }

        @Override
        public String visitAnd(Expr.And e) {
            StringBuilder sb = new StringBuilder();
            for (Expr o : e.operands()) {
                if (sb.length() > 0) {
                    sb.append(" && ");
                }
                sb.append(isJunction(o) ? "(" + condition(o) + ")" : condition(o));
            }
            return sb.toString();
        }

        @Override
        public String visitNot(Expr.Not e) {
            Expr o = e.operand();
            return "~" + (isJunction(o) ? "(" + condition(o) + ")" : condition(o));
        }

        @Override
        public String visitLiteral(Expr.Literal e) {
            if (e.value() instanceof Boolean) {
                return e.value().toString();
            }
            throw notACondition(e);
        }

        @Override
        public String visitCall(Expr.Call e) {
            return call(e);
        }

        @Override
        public String visitVar(Expr.Var e) {
            return variable(e.name(), "variable");
        }

        @Override
        public String visitText(Expr.Text e) {
            throw notACondition(e);
        }

        @Override
        public String visitTermValue(Expr.TermValue e) {
            throw notACondition(e);
        }

        @Override
        public String visitAsync(Expr.Async e) {
            throw notACondition(e);
        }

        @Override
        public String visitJoin(Expr.Join e) {
            throw notACondition(e);
        }

        private static IllegalArgumentException notACondition(Expr e) {
            return new IllegalArgumentException("not a condition: " + e);
        }
    }

    /** The right-hand side of {@code =}: a call, a join or a value. */
    private static final class RightHandSide implements Expr.Visitor<String> {
        @Override
        public String visitCall(Expr.Call e) {
            return call(e);
        }

        @Override
        public String visitJoin(Expr.Join j) {
            return "join(" + value(j.id()) + (j.timeout() == null ? "" : ", " + value(j.timeout())) + ")";
        }

        @Override
        public String visitAsync(Expr.Async e) {
            throw new IllegalArgumentException("async is written as a statement, not inside an expression");
        }

        @Override
        public String visitLiteral(Expr.Literal e) {
            return value(e);
        }

        @Override
        public String visitText(Expr.Text e) {
            return value(e);
        }

        @Override
        public String visitVar(Expr.Var e) {
            return value(e);
        }

        @Override
        public String visitTermValue(Expr.TermValue e) {
            return value(e);
        }

        @Override
        public String visitNot(Expr.Not e) {
            return value(e);
        }

        @Override
        public String visitAnd(Expr.And e) {
            return value(e);
        }

        @Override
        public String visitOr(Expr.Or e) {
            return value(e);
        }
    }

    /** The prefix of {@code actor.act:...}: a variable, a name or a string. */
    private static final class Actor implements Expr.Visitor<String> {
        @Override
        public String visitVar(Expr.Var e) {
            return variable(e.name(), "actor");
        }

        @Override
        public String visitText(Expr.Text e) {
            return textLiteral(e.raw());
        }

        @Override
        public String visitLiteral(Expr.Literal e) {
            if (e.value() instanceof Symbol) {
                Symbol s = (Symbol) e.value();
                if (!s.isVariable() && !s.isTerm() && !s.hasType()) {
                    return ident(s.getName(), "actor name");
                }
            }
            throw notAnActor(e);
        }

        @Override
        public String visitTermValue(Expr.TermValue e) {
            throw notAnActor(e);
        }

        @Override
        public String visitCall(Expr.Call e) {
            throw notAnActor(e);
        }

        @Override
        public String visitAsync(Expr.Async e) {
            throw notAnActor(e);
        }

        @Override
        public String visitJoin(Expr.Join e) {
            throw notAnActor(e);
        }

        @Override
        public String visitNot(Expr.Not e) {
            throw notAnActor(e);
        }

        @Override
        public String visitAnd(Expr.And e) {
            throw notAnActor(e);
        }

        @Override
        public String visitOr(Expr.Or e) {
            throw notAnActor(e);
        }

        private static IllegalArgumentException notAnActor(Expr e) {
            return new IllegalArgumentException("an actor prefix is a variable, a name or a string, not " + e);
        }
    }
}
