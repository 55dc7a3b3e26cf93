package io.goalmanager.asl;

import io.goalmanager.asl.ASLParser.ActorPrefixContext;
import io.goalmanager.asl.ASLParser.AndCondContext;
import io.goalmanager.asl.ASLParser.CallContext;
import io.goalmanager.asl.ASLParser.CallKindContext;
import io.goalmanager.asl.ASLParser.CondContext;
import io.goalmanager.asl.ASLParser.FalseValueContext;
import io.goalmanager.asl.ASLParser.JoinContext;
import io.goalmanager.asl.ASLParser.NameValueContext;
import io.goalmanager.asl.ASLParser.NumberValueContext;
import io.goalmanager.asl.ASLParser.PredicateContext;
import io.goalmanager.asl.ASLParser.StringValueContext;
import io.goalmanager.asl.ASLParser.TermValueContext;
import io.goalmanager.asl.ASLParser.TrueValueContext;
import io.goalmanager.asl.ASLParser.TypedValueContext;
import io.goalmanager.asl.ASLParser.UnaryCondContext;
import io.goalmanager.asl.ASLParser.ValueContext;
import io.goalmanager.asl.ASLParser.VarValueContext;
import io.goalmanager.asl.ASLParser.VariableContext;
import io.goalmanager.asl.LoadContext.TypedName;
import io.goalmanager.asl.ast.CallKind;
import io.goalmanager.asl.ast.Expr;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Variable;
import org.antlr.v4.runtime.Token;
import org.antlr.v4.runtime.tree.RuleNode;

import java.util.ArrayList;
import java.util.List;

/**
 * Builds expressions from the parse tree: conditions, calls, joins, values, and the predicates of
 * conditions, effects and predicate values. Records which variables are read and which a goal or
 * observation may leave free.
 */
final class ExpressionBuilder {
    private final LoadContext ctx;
    private final java.util.function.Predicate<String> knownOperator;
    private final Values values = new Values();
    private final Symbols symbols = new Symbols();

    /** @param knownOperator tells whether an {@code op:} name exists; null: no check */
    ExpressionBuilder(LoadContext ctx, java.util.function.Predicate<String> knownOperator) {
        this.ctx = ctx;
        this.knownOperator = knownOperator;
    }

    // ------------------------------------------------------------------ conditions

    Expr cond(CondContext c) {
        List<Expr> ors = new ArrayList<>();
        for (AndCondContext a : c.andCond()) {
            List<Expr> ands = new ArrayList<>();
            for (UnaryCondContext u : a.unaryCond()) {
                ands.add(unary(u));
            }
            ors.add(ands.size() == 1 ? ands.get(0) : new Expr.And(ands));
        }
        return ors.size() == 1 ? ors.get(0) : new Expr.Or(ors);
    }

    private Expr unary(UnaryCondContext u) {
        if (u.unaryCond() != null) {
            return new Expr.Not(unary(u.unaryCond()));
        }
        if (u.cond() != null) {
            return cond(u.cond());
        }
        if (u.TRUE() != null) {
            return new Expr.Literal(Boolean.TRUE);
        }
        if (u.FALSE() != null) {
            return new Expr.Literal(Boolean.FALSE);
        }
        if (u.call() != null) {
            return call(u.call());
        }
        if (u.variable() != null) {
            return read(u.variable());
        }
        throw new IllegalStateException("no expression builder for the condition " + u.getText());
    }

    // ------------------------------------------------------------------ calls

    Expr.Join join(JoinContext j) {
        Expr id = value(j.value(0));
        Expr timeout = j.value().size() > 1 ? value(j.value(1)) : null;
        return new Expr.Join(id, timeout, ctx.pos(j));
    }

    Expr.Call call(CallContext c) {
        Expr actor = null;
        ActorPrefixContext a = c.actorPrefix();
        if (a != null) {
            if (a.GVAR() != null || a.LVAR() != null) {
                actor = readToken(a.getStart(), (a.GVAR() != null ? a.GVAR() : a.LVAR()).getText());
            } else if (a.STRING() != null) {
                actor = new Expr.Text(AslStrings.stripQuotes(a.STRING().getText()));
            } else {
                actor = new Expr.Literal(new Symbol(a.getText()));
            }
        }
        CallKindContext k = c.callKind();
        CallKind kind = k.ACT() != null ? CallKind.ACT : k.OP() != null ? CallKind.OP
                : k.TSC() != null ? CallKind.TSC : k.OBS() != null ? CallKind.OBS : CallKind.GOAL;
        if (actor != null && kind == CallKind.OP) {
            ctx.error(a, "an operator call op: takes no actor prefix");
        }
        String name;
        if (c.callName().variable() != null) {
            // goal:!state / obs:?p: the variable holds the predicate to pursue or observe
            VariableContext nv = c.callName().variable();
            name = LoadContext.varName(nv);
            ctx.read(name, nv.getStart());
            if (kind != CallKind.GOAL && kind != CallKind.OBS) {
                ctx.error(nv, "the name of an " + kind.keyword() + ": call cannot be a variable"
                        + " (a predicate held in a variable is pursued with goal:" + name + ")");
            } else if (!c.value().isEmpty()) {
                ctx.error(c.value(0), kind.keyword() + ":" + name + " takes no arguments: " + name
                        + " holds the whole predicate");
            }
        } else {
            name = c.callName().getText();
        }
        List<Expr> args = new ArrayList<>();
        for (ValueContext v : c.value()) {
            args.add(value(v));
        }
        if (kind == CallKind.OP && knownOperator != null && !knownOperator.test(name)) {
            ctx.warning(c.callName().getStart(), "unknown operator op:" + name + " (the step will fail with FAIL_NOTFOUND)");
        }
        if ((kind == CallKind.GOAL || kind == CallKind.OBS)) {
            // the arguments of a goal or observation are predicate arguments: free variables allowed
            for (ValueContext v : c.value()) {
                declareFree(v);
            }
        }
        return new Expr.Call(kind, actor, name, args, ctx.pos(c.callKind()));
    }

    /** Variables inside goal:/obs: arguments may be free (bound by the goal's solution). */
    private void declareFree(ValueContext v) {
        if (v instanceof VarValueContext) {
            ctx.define(LoadContext.varName(((VarValueContext) v).variable()));
        }
    }

    // ------------------------------------------------------------------ values

    /** An argument, default, bound or right-hand side. */
    Expr value(ValueContext v) {
        return v.accept(values);
    }

    Expr read(VariableContext v) {
        return readToken(v.getStart(), v.getText());
    }

    private Expr readToken(Token at, String text) {
        String name = TypedName.of(text).name();
        ctx.read(name, at);
        return new Expr.Var(name);
    }

    Object number(Token t) {
        String text = t.getText();
        char last = Character.toLowerCase(text.charAt(text.length() - 1));
        String digits = stripSuffix(text);
        try {
            if (last == 'l') {
                return Long.parseLong(digits);
            }
            if (last == 'f') {
                float f = Float.parseFloat(digits);
                if (Float.isInfinite(f)) {
                    ctx.error(t, "number " + text + " is too large for a float");
                    return 0f;
                }
                return f;
            }
            if (last == 'd' || digits.contains(".") || digits.contains("e") || digits.contains("E")) {
                double d = Double.parseDouble(digits);
                if (Double.isInfinite(d)) {
                    ctx.error(t, "number " + text + " is too large for a double");
                    return 0.0;
                }
                return d;
            }
            long l = Long.parseLong(digits);
            return l >= Integer.MIN_VALUE && l <= Integer.MAX_VALUE ? (Object) (int) l : (Object) l;
        } catch (NumberFormatException e) {
            ctx.error(t, "number " + text + " is malformed or too large (a long holds at most 19 digits)");
            return 0;
        }
    }

    /** A number's text without its type suffix ({@code l f d}). */
    static String stripSuffix(String text) {
        char last = Character.toLowerCase(text.charAt(text.length() - 1));
        return last == 'l' || last == 'f' || last == 'd' ? text.substring(0, text.length() - 1) : text;
    }

    // ------------------------------------------------------------------ predicates

    Predicate predicate(PredicateContext p) {
        String name = p.ident().getText();
        List<Symbol> args = new ArrayList<>();
        for (ValueContext v : p.value()) {
            args.add(v.accept(symbols));
        }
        Predicate pred = new Predicate(name, args);
        return p.TILDE() != null ? new Predicate("not", pred) : pred;
    }

    private Predicate term(TermValueContext t) {
        List<Symbol> args = new ArrayList<>();
        for (ValueContext v : t.value()) {
            args.add(v.accept(symbols));
        }
        Predicate pred = new Predicate(t.ident().getText(), args);
        return t.TILDE() != null ? new Predicate("not", pred) : pred;
    }

    /** Fails at once on a parse tree node the visitor was not written for (a grammar alternative without a builder). */
    private static IllegalStateException noBuilder(RuleNode node) {
        return new IllegalStateException("no expression builder for " + node.getClass().getSimpleName()
                + " '" + node.getText() + "'");
    }

    /** A value as an expression: one method per alternative of the grammar's {@code value}. */
    private final class Values extends ASLBaseVisitor<Expr> {
        @Override
        public Expr visitTermValue(TermValueContext v) {
            return new Expr.TermValue(term(v));
        }

        @Override
        public Expr visitVarValue(VarValueContext v) {
            return read(v.variable());
        }

        @Override
        public Expr visitNumberValue(NumberValueContext v) {
            return new Expr.Literal(number(v.NUMBER().getSymbol()));
        }

        @Override
        public Expr visitStringValue(StringValueContext v) {
            return new Expr.Text(AslStrings.stripQuotes(v.STRING().getText()));
        }

        @Override
        public Expr visitTrueValue(TrueValueContext v) {
            return new Expr.Literal(Boolean.TRUE);
        }

        @Override
        public Expr visitFalseValue(FalseValueContext v) {
            return new Expr.Literal(Boolean.FALSE);
        }

        @Override
        public Expr visitTypedValue(TypedValueContext t) {
            return new Expr.Literal(new Symbol(t.ident(0).getText(), t.ident(1).getText()));
        }

        @Override
        public Expr visitNameValue(NameValueContext v) {
            return new Expr.Literal(new Symbol(v.getText()));
        }

        @Override
        public Expr visitChildren(RuleNode node) {
            throw noBuilder(node);
        }
    }

    /** A value inside a predicate: variables are FOL variables (free when unbound). */
    private final class Symbols extends ASLBaseVisitor<Symbol> {
        @Override
        public Symbol visitTermValue(TermValueContext v) {
            return term(v);
        }

        @Override
        public Symbol visitVarValue(VarValueContext v) {
            TypedName n = TypedName.of(v.getText());
            ctx.define(n.name());
            return new Variable(n.name(), n.semanticType());
        }

        @Override
        public Symbol visitNumberValue(NumberValueContext v) {
            return new Symbol(number(v.NUMBER().getSymbol()).toString());
        }

        @Override
        public Symbol visitStringValue(StringValueContext v) {
            return new Symbol(AslStrings.unescape(AslStrings.stripQuotes(v.getText())));
        }

        @Override
        public Symbol visitTypedValue(TypedValueContext t) {
            return new Symbol(t.ident(0).getText(), t.ident(1).getText());
        }

        @Override
        public Symbol visitTrueValue(TrueValueContext v) {
            return name(v); // the constant true
        }

        @Override
        public Symbol visitFalseValue(FalseValueContext v) {
            return name(v);
        }

        @Override
        public Symbol visitNameValue(NameValueContext v) {
            return name(v);
        }

        private Symbol name(ValueContext v) {
            String text = v.getText();
            char first = text.charAt(0);
            if ((Character.isUpperCase(first) || first == '_') && text.indexOf('.') < 0) {
                return new Variable(text); // Prolog convention: a capitalised name is a variable
            }
            return new Symbol(text);
        }

        @Override
        public Symbol visitChildren(RuleNode node) {
            throw noBuilder(node);
        }
    }
}
