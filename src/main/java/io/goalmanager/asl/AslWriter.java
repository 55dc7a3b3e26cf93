package io.goalmanager.asl;

import io.goalmanager.asl.ast.ActionDefinition;
import io.goalmanager.asl.ast.ConditionAtom;
import io.goalmanager.asl.ast.ConditionClause;
import io.goalmanager.asl.ast.EffectSpec;
import io.goalmanager.asl.ast.Expr;
import io.goalmanager.asl.ast.InterruptHook;
import io.goalmanager.asl.ast.Observability;
import io.goalmanager.asl.ast.RecoveryField;
import io.goalmanager.asl.ast.Role;
import io.goalmanager.asl.ast.Stmt;
import io.goalmanager.fol.Symbol;

import java.util.List;
import java.util.Locale;

import static io.goalmanager.asl.LiteralWriter.doubleText;
import static io.goalmanager.asl.LiteralWriter.ident;
import static io.goalmanager.asl.LiteralWriter.predicate;
import static io.goalmanager.asl.LiteralWriter.variable;

/**
 * Writes action definitions back as ASL text: loading the text again gives equal definitions.
 * Used by the editor's save and export.
 *
 * <p>Types are written by their full class names ({@code java.lang.String}, {@code int},
 * {@code java.util.List[]}); the project's own types that the loader finds without an import are
 * written by their simple names ({@code Symbol}, {@code Predicate}, {@code ActionStatus}), so the
 * text needs no imports. Every definition the {@link AslLoader} produces can be written. A
 * definition built by hand that holds something ASL cannot say (a call used as a call argument, a
 * name that is not an identifier where the grammar wants one, a NaN literal, ...) makes the writer
 * throw {@link IllegalArgumentException} rather than produce text that would load differently.
 * ASL has no syntax for side effects, so {@link EffectSpec#sideEffect()} is not written.
 *
 * <p>This class writes definitions; {@link StatementWriter} statements, {@link ExpressionWriter}
 * expressions, {@link LiteralWriter} literals, predicates and names.
 */
public final class AslWriter {
    private final StringBuilder out = new StringBuilder();
    // one per writer: a type resolver caches what it looked up
    private final TypeNames types = new TypeNames();
    private final StatementWriter statements = new StatementWriter(out, types);

    private AslWriter() {
    }

    /** One definition as ASL text, ending with a newline. */
    public static String write(ActionDefinition definition) {
        AslWriter w = new AslWriter();
        w.action(definition);
        return w.out.toString();
    }

    /** A whole script file: the definitions one after the other, separated by a blank line. */
    public static String writeFile(List<ActionDefinition> definitions) {
        StringBuilder sb = new StringBuilder();
        for (ActionDefinition d : definitions) {
            if (sb.length() > 0) {
                sb.append('\n');
            }
            sb.append(write(d));
        }
        return sb.toString();
    }

    /** A predicate or other FOL symbol as ASL writes it inside conditions, effects and arguments. */
    public static String writeSymbol(Symbol symbol) {
        StringBuilder sb = new StringBuilder();
        LiteralWriter.symbol(symbol, sb);
        return sb.toString();
    }

    /** A statement as ASL text (one or more lines, indented by {@code depth} levels). */
    public static String writeStatement(Stmt statement, int depth) {
        AslWriter w = new AslWriter();
        w.statements.write(statement, depth);
        return w.out.toString();
    }

    /** An expression as ASL writes it where a value is expected (arguments, defaults, right-hand sides). */
    public static String writeExpr(Expr expr) {
        return ExpressionWriter.rightHandSide(expr);
    }

    // ---------------------------------------------------------------- definitions

    private void action(ActionDefinition d) {
        out.append('(');
        roles(d.returns());
        out.append(") = ").append(ident(d.name(), "action name"));
        if (d.description() != null) {
            out.append('[').append(AslStrings.quote(d.description())).append(']');
        }
        out.append('(');
        roles(d.inputs());
        out.append(") {\n");
        boolean header = false;
        header |= setting("benefit", d.benefit());
        header |= setting("cost", d.cost());
        header |= setting("minurg", d.minUrgency());
        header |= setting("maxurg", d.maxUrgency());
        if (d.timeout() != null) {
            line(1).append("timeout = ").append(d.timeout()).append(";\n");
            header = true;
        }
        if (!d.conditions().isEmpty()) {
            conditions(d.conditions());
            header = true;
        }
        if (!d.effects().isEmpty()) {
            effects(d.effects());
            header = true;
        }
        if (!d.locks().isEmpty()) {
            line(1).append("locks : ");
            for (int i = 0; i < d.locks().size(); i++) {
                out.append(i > 0 ? ", " : "").append(ident(d.locks().get(i), "lock name"));
            }
            out.append(";\n");
            header = true;
        }
        for (Symbol p : d.observes()) {
            line(1).append("observes : ").append(predicate(p)).append(";\n");
            header = true;
        }
        if (!d.hooks().isEmpty()) {
            hooks(d.hooks());
            header = true;
        }
        if (!d.recovery().isEmpty()) {
            recovery(d.recovery());
            header = true;
        }
        if (header && !d.body().isEmpty()) {
            out.append('\n'); // a blank line between the declarations and the steps reads better
        }
        for (Stmt s : d.body().statements()) {
            statements.write(s, 1);
        }
        out.append("}\n");
    }

    private void roles(List<Role> roles) {
        for (int i = 0; i < roles.size(); i++) {
            Role r = roles.get(i);
            if (i > 0) {
                out.append(", ");
            }
            out.append(types.of(r.type())).append(' ').append(variable(r.name(), "role"));
            if (r.semanticType() != null) {
                out.append(':').append(ident(r.semanticType(), "semantic type"));
            }
            if (r.defaultValue() != null) {
                out.append(" = ").append(ExpressionWriter.value(r.defaultValue()));
            }
        }
    }

    private boolean setting(String name, Double value) {
        if (value == null) {
            return false;
        }
        line(1).append(name).append(" = ").append(doubleText(value)).append(";\n");
        return true;
    }

    private void conditions(List<ConditionClause> clauses) {
        line(1).append("conditions : {\n");
        for (ConditionClause c : clauses) {
            String kind = c.kind().name().toLowerCase(Locale.ROOT);
            if (c.options().size() == 1) {
                condition(kind, c.options().get(0), 2);
            } else {
                line(2).append("or : {\n");
                for (ConditionAtom a : c.options()) {
                    condition(kind, a, 3);
                }
                line(2).append("}\n");
            }
        }
        line(1).append("}\n");
    }

    private void condition(String kind, ConditionAtom a, int depth) {
        line(depth).append(kind).append(flag(a.observability())).append(" : ")
                .append(predicate(a.predicate())).append(";\n");
    }

    private void effects(List<EffectSpec> effects) {
        line(1).append("effects : {\n");
        for (EffectSpec e : effects) {
            line(2).append(e.type().name().toLowerCase(Locale.ROOT)).append(flag(e.observability()))
                    .append(" : ").append(predicate(e.predicate())).append(";\n");
        }
        line(1).append("}\n");
    }

    private static String flag(Observability o) {
        switch (o) {
            case OBSERVE:
                return " obs";
            case INFER:
                return " infer";
            default:
                return "";
        }
    }

    private void hooks(List<InterruptHook> hooks) {
        line(1).append("onInterrupt : {\n");
        for (InterruptHook h : hooks) {
            line(2).append(h.kind().name().toLowerCase(Locale.ROOT)).append(" : ");
            if (h.reset()) {
                out.append("reset");
            } else if (h.call() != null) {
                out.append(ExpressionWriter.call(h.call()));
            } else {
                throw new IllegalArgumentException("an onInterrupt hook needs a call or reset");
            }
            out.append(";\n");
        }
        line(1).append("}\n");
    }

    private void recovery(List<RecoveryField> fields) {
        line(1).append("recovery : {\n");
        for (RecoveryField f : fields) {
            line(2).append(ident(f.name(), "recovery field")).append(" : {");
            for (int i = 0; i < f.values().size(); i++) {
                out.append(i > 0 ? ", " : "").append(ExpressionWriter.value(f.values().get(i)));
            }
            out.append("}\n");
        }
        line(1).append("}\n");
    }

    private StringBuilder line(int depth) {
        return StatementWriter.indent(out, depth);
    }
}
