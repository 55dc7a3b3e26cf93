package io.goalmanager.asl;

import io.goalmanager.asl.ast.ActionDefinition;
import io.goalmanager.asl.ast.Block;
import io.goalmanager.asl.ast.ConditionAtom;
import io.goalmanager.asl.ast.ConditionClause;
import io.goalmanager.asl.ast.EffectSpec;
import io.goalmanager.asl.ast.Expr;
import io.goalmanager.asl.ast.InterruptHook;
import io.goalmanager.asl.ast.Observability;
import io.goalmanager.asl.ast.RecoveryField;
import io.goalmanager.asl.ast.Role;
import io.goalmanager.asl.ast.Stmt;
import io.goalmanager.asl.ast.TypeRef;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;

import java.util.List;
import java.util.Locale;
import java.util.regex.Pattern;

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
 */
public final class AslWriter {
    private static final String INDENT = "    ";
    private static final Pattern NAME = Pattern.compile("[a-zA-Z_$][a-zA-Z0-9_$]*");
    private static final Pattern NUMBER =
            Pattern.compile("-?([0-9]+(\\.[0-9]+)?|\\.[0-9]+)([eE][+-]?[0-9]+)?");
    private static final Pattern VARIABLE = Pattern.compile("[?!][a-zA-Z_$][a-zA-Z0-9_$]*");

    private final StringBuilder out = new StringBuilder();
    // one resolver per writer: it tells whether a simple type name reads back as the same class
    private final TypeResolver types = new TypeResolver(defaultLoader());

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
        symbol(symbol, sb);
        return sb.toString();
    }

    /** A statement as ASL text (one or more lines, indented by {@code depth} levels). */
    public static String writeStatement(Stmt statement, int depth) {
        AslWriter w = new AslWriter();
        w.stmt(statement, depth);
        return w.out.toString();
    }

    /** An expression as ASL writes it where a value is expected (arguments, defaults, right-hand sides). */
    public static String writeExpr(Expr expr) {
        return new AslWriter().rhs(expr);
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
            stmt(s, 1);
        }
        out.append("}\n");
    }

    private void roles(List<Role> roles) {
        for (int i = 0; i < roles.size(); i++) {
            Role r = roles.get(i);
            if (i > 0) {
                out.append(", ");
            }
            out.append(typeName(r.type())).append(' ').append(variable(r.name(), "role"));
            if (r.semanticType() != null) {
                out.append(':').append(ident(r.semanticType(), "semantic type"));
            }
            if (r.defaultValue() != null) {
                out.append(" = ").append(value(r.defaultValue()));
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
                out.append(call(h.call()));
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
                out.append(i > 0 ? ", " : "").append(value(f.values().get(i)));
            }
            out.append("}\n");
        }
        line(1).append("}\n");
    }

    // ---------------------------------------------------------------- statements

    private void block(Block b, int depth) {
        if (b.isEmpty()) {
            out.append("{ }");
            return;
        }
        out.append("{\n");
        for (Stmt s : b.statements()) {
            stmt(s, depth + 1);
        }
        line(depth).append('}');
    }

    private void stmt(Stmt s, int depth) {
        if (s instanceof Stmt.Eval) {
            Expr e = ((Stmt.Eval) s).expr();
            line(depth);
            if (e instanceof Expr.Async) {
                out.append("async ");
                block(((Expr.Async) e).body(), depth);
                out.append('\n');
            } else if (e instanceof Expr.Call || e instanceof Expr.Join) {
                out.append(rhs(e)).append(";\n");
            } else {
                throw new IllegalArgumentException("only a call, async or join can stand alone as a statement: " + e);
            }
        } else if (s instanceof Stmt.Assign) {
            assign((Stmt.Assign) s, depth);
        } else if (s instanceof Stmt.Declare) {
            Stmt.Declare d = (Stmt.Declare) s;
            line(depth).append(typeName(d.type())).append(' ').append(variable(d.name(), "variable"));
            if (d.init() instanceof Expr.Async) {
                out.append(" = async ");
                block(((Expr.Async) d.init()).body(), depth);
            } else if (d.init() != null) {
                out.append(" = ").append(rhs(d.init()));
            }
            out.append(";\n");
        } else if (s instanceof Stmt.If) {
            Stmt.If f = (Stmt.If) s;
            line(depth);
            for (int i = 0; i < f.branches().size(); i++) {
                Stmt.Branch br = f.branches().get(i);
                out.append(i == 0 ? "if (" : " elseif (").append(cond(br.condition())).append(") ");
                block(br.body(), depth);
            }
            if (!f.otherwise().isEmpty()) {
                out.append(" else ");
                block(f.otherwise(), depth);
            }
            out.append('\n');
        } else if (s instanceof Stmt.While) {
            Stmt.While w = (Stmt.While) s;
            line(depth);
            if (w.doWhile()) {
                out.append("do ");
                block(w.body(), depth);
                out.append(" while (").append(cond(w.condition())).append(");\n");
            } else {
                out.append("while (").append(cond(w.condition())).append(") ");
                block(w.body(), depth);
                out.append('\n');
            }
        } else if (s instanceof Stmt.For) {
            forStmt((Stmt.For) s, depth);
        } else if (s instanceof Stmt.Foreach) {
            Stmt.Foreach f = (Stmt.Foreach) s;
            // the space before ':' matters: "!x:list" would read as a typed variable
            line(depth).append("foreach (").append(variable(f.variable(), "loop variable")).append(" : ")
                    .append(value(f.collection())).append(") ");
            block(f.body(), depth);
            out.append('\n');
        } else if (s instanceof Stmt.Try) {
            tryStmt((Stmt.Try) s, depth);
        } else if (s instanceof Stmt.Exit) {
            Stmt.Exit x = (Stmt.Exit) s;
            line(depth).append("exit(");
            if (x.status() != null) {
                out.append(value(x.status()));
                if (x.condition() != null) {
                    out.append(", ").append(value(x.condition()));
                }
            } else if (x.condition() != null) {
                throw new IllegalArgumentException("exit with a condition needs a status");
            }
            out.append(");\n");
        } else if (s instanceof Stmt.Return) {
            line(depth).append("return;\n");
        } else {
            throw new IllegalArgumentException("unknown statement " + s);
        }
    }

    private void assign(Stmt.Assign a, int depth) {
        List<String> targets = a.targets();
        if (targets.isEmpty()) {
            throw new IllegalArgumentException("an assignment needs a target");
        }
        Expr v = a.value();
        boolean call = v instanceof Expr.Call;
        if (targets.size() > 1 && !call) {
            throw new IllegalArgumentException("only a call gives several values: " + a);
        }
        line(depth);
        if (targets.size() == 1) {
            out.append(variable(targets.get(0), "assignment target"));
        } else {
            out.append('(');
            for (int i = 0; i < targets.size(); i++) {
                out.append(i > 0 ? ", " : "").append(variable(targets.get(i), "assignment target"));
            }
            out.append(')');
        }
        out.append(" = ");
        if (v instanceof Expr.Async) {
            out.append("async ");
            block(((Expr.Async) v).body(), depth);
            out.append('\n');
        } else {
            out.append(rhs(v)).append(";\n");
        }
    }

    private void forStmt(Stmt.For f, int depth) {
        String v = variable(f.variable(), "loop variable");
        line(depth).append("for (").append(v);
        if (f.init() != null) {
            out.append(" = ").append(value(f.init()));
        }
        out.append("; ").append(v).append(' ').append(comparison(f.comparison())).append(' ')
                .append(value(f.bound())).append("; ").append(v);
        switch (f.update()) {
            case "++":
            case "--":
                out.append(f.update());
                break;
            case "+=":
            case "-=":
            case "*=":
            case "/=":
                out.append(' ').append(f.update()).append(' ').append(value(f.step()));
                break;
            case "=":
                if (!(f.step() instanceof Expr.Call)) {
                    throw new IllegalArgumentException("a for update '=' takes a call");
                }
                out.append(" = ").append(call((Expr.Call) f.step()));
                break;
            default:
                throw new IllegalArgumentException("unknown for update '" + f.update() + "'");
        }
        out.append(") ");
        block(f.body(), depth);
        out.append('\n');
    }

    private static String comparison(String c) {
        switch (c) {
            case "lt":
            case "le":
            case "gt":
            case "ge":
            case "==":
            case "!=":
                return c;
            default:
                throw new IllegalArgumentException("unknown comparison '" + c + "'");
        }
    }

    private void tryStmt(Stmt.Try t, int depth) {
        line(depth).append("try ");
        block(t.body(), depth);
        for (Stmt.Catch c : t.catches()) {
            out.append(" catch (");
            if (c.status() != null) {
                out.append(ident(c.status(), "catch status"));
                if (c.variable() != null) {
                    out.append(", ");
                }
            }
            if (c.variable() != null) {
                out.append(variable(c.variable(), "catch variable"));
            }
            out.append(") ");
            block(c.body(), depth);
        }
        if (t.finallyBlock() != null) {
            out.append(" finally ");
            block(t.finallyBlock(), depth);
        }
        out.append('\n');
    }

    // ---------------------------------------------------------------- expressions

    /** The right-hand side of an assignment or declaration: a call, a join or a value. */
    private String rhs(Expr e) {
        if (e instanceof Expr.Call) {
            return call((Expr.Call) e);
        }
        if (e instanceof Expr.Join) {
            Expr.Join j = (Expr.Join) e;
            return "join(" + value(j.id()) + (j.timeout() == null ? "" : ", " + value(j.timeout())) + ")";
        }
        if (e instanceof Expr.Async) {
            throw new IllegalArgumentException("async is written as a statement, not inside an expression");
        }
        return value(e);
    }

    private String call(Expr.Call c) {
        StringBuilder sb = new StringBuilder();
        if (c.actor() != null) {
            sb.append(actor(c.actor())).append('.');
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

    private String actor(Expr a) {
        if (a instanceof Expr.Var) {
            return variable(((Expr.Var) a).name(), "actor");
        }
        if (a instanceof Expr.Text) {
            return textLiteral(((Expr.Text) a).raw());
        }
        if (a instanceof Expr.Literal && ((Expr.Literal) a).value() instanceof Symbol) {
            Symbol s = (Symbol) ((Expr.Literal) a).value();
            if (!s.isVariable() && !s.isTerm() && !s.hasType()) {
                return ident(s.getName(), "actor name");
            }
        }
        throw new IllegalArgumentException("an actor prefix is a variable, a name or a string, not " + a);
    }

    /** A condition of if/elseif/while: ||, &&, ~, true, false, calls and variables. */
    private String cond(Expr e) {
        if (e instanceof Expr.Or) {
            StringBuilder sb = new StringBuilder();
            for (Expr o : ((Expr.Or) e).operands()) {
                if (sb.length() > 0) {
                    sb.append(" || ");
                }
                // a nested || keeps its parentheses: the loader reads a || b || c as one flat list
                sb.append(o instanceof Expr.Or ? "(" + cond(o) + ")" : cond(o));
            }
            return sb.toString();
        }
        if (e instanceof Expr.And) {
            StringBuilder sb = new StringBuilder();
            for (Expr o : ((Expr.And) e).operands()) {
                if (sb.length() > 0) {
                    sb.append(" && ");
                }
                sb.append(o instanceof Expr.Or || o instanceof Expr.And ? "(" + cond(o) + ")" : cond(o));
            }
            return sb.toString();
        }
        if (e instanceof Expr.Not) {
            Expr o = ((Expr.Not) e).operand();
            return "~" + (o instanceof Expr.Or || o instanceof Expr.And ? "(" + cond(o) + ")" : cond(o));
        }
        if (e instanceof Expr.Literal && ((Expr.Literal) e).value() instanceof Boolean) {
            return ((Expr.Literal) e).value().toString();
        }
        if (e instanceof Expr.Call) {
            return call((Expr.Call) e);
        }
        if (e instanceof Expr.Var) {
            return variable(((Expr.Var) e).name(), "variable");
        }
        throw new IllegalArgumentException("not a condition: " + e);
    }

    /** A value: argument, default, bound, right-hand side of a plain assignment. */
    private String value(Expr e) {
        if (e instanceof Expr.Var) {
            return variable(((Expr.Var) e).name(), "variable");
        }
        if (e instanceof Expr.Text) {
            return textLiteral(((Expr.Text) e).raw());
        }
        if (e instanceof Expr.TermValue) {
            return termValue(((Expr.TermValue) e).term());
        }
        if (e instanceof Expr.Literal) {
            return literal(((Expr.Literal) e).value());
        }
        throw new IllegalArgumentException("not a value (calls cannot be arguments): " + e);
    }

    private static String literal(Object v) {
        if (v instanceof Boolean) {
            return v.toString();
        }
        if (v instanceof Integer) {
            return v.toString();
        }
        if (v instanceof Long) {
            return v + "l"; // without the suffix a small number would read back as an Integer
        }
        if (v instanceof Float) {
            float f = (Float) v;
            if (Float.isNaN(f) || Float.isInfinite(f)) {
                throw new IllegalArgumentException("ASL has no literal for " + f);
            }
            return Float.toString(f) + "f";
        }
        if (v instanceof Double) {
            return doubleText((Double) v);
        }
        if (v instanceof Symbol && !(v instanceof Variable) && !(v instanceof Term)) {
            Symbol s = (Symbol) v;
            if (s.hasType()) {
                return ident(s.getName(), "typed constant") + ":" + ident(s.getType(), "semantic type");
            }
            if (isQualifiedName(s.getName())) {
                return s.getName();
            }
            throw new IllegalArgumentException("the symbol '" + s.getName() + "' is not a name ASL can write bare");
        }
        throw new IllegalArgumentException("ASL has no literal for " + v + " (" + (v == null ? "null" : v.getClass().getName()) + ")");
    }

    private static String doubleText(double d) {
        if (Double.isNaN(d) || Double.isInfinite(d)) {
            throw new IllegalArgumentException("ASL has no literal for " + d);
        }
        return Double.toString(d); // always holds a '.' or an exponent, so it reads back as a Double
    }

    /** A predicate value in an argument position: {@code goal(mostRecent)}; {@code not(p)} stays as written. */
    private static String termValue(Term t) {
        StringBuilder sb = new StringBuilder();
        term(t, sb);
        return sb.toString();
    }

    /** A predicate of a condition, effect or observes declaration. */
    private static String predicate(Symbol p) {
        if (!(p instanceof Term)) {
            return ident(p.getName(), "predicate name") + "()";
        }
        return termValue((Term) p);
    }

    private static void term(Term t, StringBuilder sb) {
        sb.append(ident(t.getName(), "predicate name")).append('(');
        List<Symbol> args = t.getArgs();
        for (int i = 0; i < args.size(); i++) {
            if (i > 0) {
                sb.append(',');
            }
            symbol(args.get(i), sb);
        }
        sb.append(')');
    }

    /**
     * A symbol inside a predicate. The loader reads a bare capitalised name as a Prolog variable, a
     * number through its Java type, and a string as a constant with exactly that name, so a
     * constant that would not read back as itself is quoted.
     */
    private static void symbol(Symbol s, StringBuilder sb) {
        if (s instanceof Term) {
            term((Term) s, sb);
            return;
        }
        String name = s.getName();
        if (s.isVariable()) {
            if (VARIABLE.matcher(name).matches()) {
                sb.append(name);
                if (s.hasType()) {
                    sb.append(':').append(ident(s.getType(), "semantic type"));
                }
                return;
            }
            if (!s.hasType() && isPrologVariable(name)) {
                sb.append(name);
                return;
            }
            throw new IllegalArgumentException("the variable '" + s + "' cannot be written in ASL");
        }
        if (s.hasType()) {
            sb.append(ident(name, "typed constant")).append(':').append(ident(s.getType(), "semantic type"));
            return;
        }
        if (isQualifiedName(name) && !isPrologVariable(name) || name.equals("true") || name.equals("false")) {
            sb.append(name); // inside a predicate a bare true/false is the constant of that name
        } else if (NUMBER.matcher(name).matches() && name.equals(numberSymbolName(name))) {
            sb.append(name);
        } else {
            sb.append(AslStrings.quote(name));
        }
    }

    /** A bare name the loader turns into a Prolog variable inside a predicate. */
    private static boolean isPrologVariable(String name) {
        return isIdent(name) && (Character.isUpperCase(name.charAt(0)) || name.charAt(0) == '_');
    }

    /** The symbol name the loader gives the number {@code text}: its Java value printed. */
    private static String numberSymbolName(String text) {
        try {
            if (text.contains(".") || text.contains("e") || text.contains("E")) {
                return Double.toString(Double.parseDouble(text));
            }
            long l = Long.parseLong(text);
            return Long.toString(l);
        } catch (NumberFormatException e) {
            return null;
        }
    }

    /** A string literal whose content between the quotes is {@code raw}, escapes kept as written. */
    private static String textLiteral(String raw) {
        StringBuilder sb = new StringBuilder(raw.length() + 2).append('"');
        for (int i = 0; i < raw.length(); i++) {
            char c = raw.charAt(i);
            if (c == '\\') {
                if (i + 1 < raw.length()) {
                    sb.append(c).append(raw.charAt(++i)); // an escape pair stays as it was
                } else {
                    sb.append("\\\\"); // a lone trailing backslash would swallow the closing quote
                }
            } else if (c == '"') {
                sb.append("\\\"");
            } else {
                sb.append(c);
            }
        }
        return sb.append('"').toString();
    }

    // ---------------------------------------------------------------- names and types

    /** A type by its full name; one whose class was missing when loaded, by the name it had. */
    private String typeName(TypeRef t) {
        if (t.isMissing()) {
            String dims = "";
            for (Class<?> c = t.type(); c.isArray(); c = c.getComponentType()) {
                dims += "[]";
            }
            return t.missing() + dims;
        }
        return typeName(t.type());
    }

    private String typeName(Class<?> c) {
        if (c.isArray()) {
            return typeName(c.getComponentType()) + "[]";
        }
        if (c.isPrimitive()) {
            return c.getName();
        }
        String simple = c.getSimpleName();
        if (c.getName().startsWith("io.goalmanager.") && !simple.isEmpty() && types.resolve(simple) == c) {
            return simple;
        }
        return c.getName();
    }

    private static String variable(String name, String what) {
        if (name == null || !VARIABLE.matcher(name).matches()) {
            throw new IllegalArgumentException("the " + what + " '" + name + "' is not a ?variable or !variable");
        }
        return name;
    }

    private static String ident(String name, String what) {
        if (name == null || !isIdent(name)) {
            throw new IllegalArgumentException("the " + what + " '" + name + "' is not an identifier");
        }
        return name;
    }

    /** A NAME token or keyword, which the grammar accepts wherever a name is expected. */
    private static boolean isIdent(String s) {
        return NAME.matcher(s).matches() && !s.equals("true") && !s.equals("false");
    }

    private static boolean isQualifiedName(String s) {
        if (s.isEmpty()) {
            return false;
        }
        for (String part : s.split("\\.", -1)) {
            if (!isIdent(part)) {
                return false;
            }
        }
        return true;
    }

    private StringBuilder line(int depth) {
        for (int i = 0; i < depth; i++) {
            out.append(INDENT);
        }
        return out;
    }

    private static ClassLoader defaultLoader() {
        ClassLoader cl = Thread.currentThread().getContextClassLoader();
        return cl != null ? cl : AslWriter.class.getClassLoader();
    }
}
