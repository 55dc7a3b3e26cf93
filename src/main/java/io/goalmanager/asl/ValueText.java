package io.goalmanager.asl;

import io.goalmanager.asl.ast.Expr;

/**
 * A value (a role's default, an argument) as plain text for display: the editor's tree and the
 * HTTP API's action views. Not ASL: {@link AslWriter} writes text that loads again.
 */
public final class ValueText implements Expr.Visitor<String> {
    private static final ValueText QUOTED = new ValueText(true);
    private static final ValueText BARE = new ValueText(false);

    private final boolean quoteStrings;

    private ValueText(boolean quoteStrings) {
        this.quoteStrings = quoteStrings;
    }

    /**
     * The text of {@code e}: a string as written between its quotes (with them when
     * {@code quoteStrings}), a literal's value, a variable's name, a predicate's canonical text.
     */
    public static String of(Expr e, boolean quoteStrings) {
        return e.accept(quoteStrings ? QUOTED : BARE);
    }

    @Override
    public String visitText(Expr.Text e) {
        return quoteStrings ? "\"" + e.raw() + "\"" : e.raw();
    }

    @Override
    public String visitLiteral(Expr.Literal e) {
        return String.valueOf(e.value());
    }

    @Override
    public String visitVar(Expr.Var e) {
        return e.name();
    }

    @Override
    public String visitTermValue(Expr.TermValue e) {
        return e.term().toString();
    }

    // the grammar allows only the four above as values; the others show as their records print

    @Override
    public String visitCall(Expr.Call e) {
        return e.toString();
    }

    @Override
    public String visitAsync(Expr.Async e) {
        return e.toString();
    }

    @Override
    public String visitJoin(Expr.Join e) {
        return e.toString();
    }

    @Override
    public String visitNot(Expr.Not e) {
        return e.toString();
    }

    @Override
    public String visitAnd(Expr.And e) {
        return e.toString();
    }

    @Override
    public String visitOr(Expr.Or e) {
        return e.toString();
    }
}
