package io.goalmanager.asl;

import io.goalmanager.annotations.ConditionType;
import io.goalmanager.annotations.EffectType;
import io.goalmanager.asl.ASLParser.*;
import io.goalmanager.asl.ast.ActionDefinition;
import io.goalmanager.asl.ast.Block;
import io.goalmanager.asl.ast.CallKind;
import io.goalmanager.asl.ast.ConditionAtom;
import io.goalmanager.asl.ast.ConditionClause;
import io.goalmanager.asl.ast.EffectSpec;
import io.goalmanager.asl.ast.Expr;
import io.goalmanager.asl.ast.InterruptHook;
import io.goalmanager.asl.ast.Observability;
import io.goalmanager.asl.ast.Pos;
import io.goalmanager.asl.ast.RecoveryField;
import io.goalmanager.asl.ast.Role;
import io.goalmanager.asl.ast.Stmt;
import io.goalmanager.asl.ast.TypeRef;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;
import io.goalmanager.goal.ActionStatus;
import org.antlr.v4.runtime.BailErrorStrategy;
import org.antlr.v4.runtime.CharStreams;
import org.antlr.v4.runtime.CommonTokenStream;
import org.antlr.v4.runtime.ParserRuleContext;
import org.antlr.v4.runtime.Token;
import org.antlr.v4.runtime.atn.PredictionMode;
import org.antlr.v4.runtime.misc.ParseCancellationException;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * Loads ASL scripts: parses the text with the ANTLR grammar and turns the parse tree into
 * {@link ActionDefinition}s with resolved types, predicates and statement trees.
 *
 * <p>Every syntax and semantic error of a file is reported as {@code FILE:LINE:COLUMN: message};
 * a file with an error gives no definitions at all. What DIARC's loader only logs is a warning
 * here, and the file loads: an {@code op:} name the operator library does not know, a class that
 * is not on the class path (the variable holds any value), a variable never declared (it starts
 * unbound), a misspelt catch status (the catch takes every failure), and a {@code ;} missing right
 * before a {@code }} (put in; the one syntax problem that is repaired).
 */
public final class AslLoader {
    private static final Set<String> SETTINGS = Set.of("benefit", "cost", "minurg", "maxurg", "timeout");
    private static final List<String> CONDITION_KINDS = List.of("pre", "overall", "obligation");
    private static final List<String> EFFECT_TYPES = List.of("always", "success", "failure", "nonperf");
    /** Packages whose classes an unknown simple type name most likely meant. */
    private static final List<String> HINT_PACKAGES = List.of("java.util.", "java.util.concurrent.", "java.io.");

    private static final List<String> STATUS_NAMES =
            java.util.Arrays.stream(ActionStatus.values()).map(Enum::name).toList();

    private final ClassLoader classLoader;
    private final java.util.function.Predicate<String> knownOperator;
    /** Type names resolved through the class loader, shared by every file this loader loads. */
    private final Map<String, java.util.Optional<Class<?>>> typeCache = new java.util.concurrent.ConcurrentHashMap<>();

    /** A loader resolving types with the context class loader, without operator checks. */
    public AslLoader() {
        this(null, null);
    }

    /**
     * @param classLoader   resolves Java type names (null: the thread's context class loader)
     * @param knownOperator tells whether an {@code op:} name exists; null disables the warning
     */
    public AslLoader(ClassLoader classLoader, java.util.function.Predicate<String> knownOperator) {
        this.classLoader = classLoader != null ? classLoader
                : Thread.currentThread().getContextClassLoader() != null
                ? Thread.currentThread().getContextClassLoader() : AslLoader.class.getClassLoader();
        this.knownOperator = knownOperator;
    }

    /** Loads a script file. An unreadable file is an error at 1:1. */
    public LoadResult load(Path file) {
        String text;
        try {
            text = Files.readString(file, StandardCharsets.UTF_8);
        } catch (IOException | RuntimeException e) {
            String why = e instanceof java.nio.file.NoSuchFileException ? "no such file" : e.getMessage();
            return new LoadResult(file.toString(), List.of(),
                    List.of(new AslProblem(file.toString(), 1, 1, AslProblem.Severity.ERROR, "cannot read file: " + why)));
        }
        return load(text, file.toString());
    }

    /** Loads script text; {@code source} names it in problems. */
    public LoadResult load(String text, String source) {
        try {
            return loadText(text, source);
        } catch (StackOverflowError e) {
            // the parser and the tree walk recurse once per nesting level; a machine-made file can
            // nest deeper than any thread's stack, and that must be a load error, not a crash
            return new LoadResult(source, List.of(), List.of(new AslProblem(source, 1, 1, AslProblem.Severity.ERROR,
                    "the script nests too deeply to be loaded (parentheses, braces or terms inside each other)")));
        }
    }

    private LoadResult loadText(String text, String source) {
        SyntaxErrors syntax = new SyntaxErrors(source);
        ScriptContext tree = parse(text, source, syntax);
        if (syntax.hasErrors()) {
            return new LoadResult(source, List.of(), syntax.problems());
        }
        Builder b = new Builder(source);
        b.problems.addAll(syntax.problems()); // warnings: a ';' taken as written before a '}'
        List<ActionDefinition> defs = b.script(tree);
        b.problems.sort(Comparator.comparingInt(AslProblem::line).thenComparingInt(AslProblem::column));
        boolean error = b.problems.stream().anyMatch(AslProblem::isError);
        return new LoadResult(source, error ? List.of() : defs, b.problems);
    }

    private static ScriptContext parse(String text, String source, SyntaxErrors syntax) {
        ASLLexer lexer = new ASLLexer(CharStreams.fromString(text, source));
        lexer.removeErrorListeners();
        CommonTokenStream tokens = new CommonTokenStream(lexer);
        ASLParser parser = new ASLParser(tokens);
        parser.removeErrorListeners();
        // Fast path: SLL prediction that gives up at the first problem; only then the full LL parse.
        parser.getInterpreter().setPredictionMode(PredictionMode.SLL);
        parser.setErrorHandler(new BailErrorStrategy());
        try {
            return parser.script();
        } catch (ParseCancellationException e) {
            tokens.seek(0);
            parser.reset();
            parser.addErrorListener(syntax);
            parser.setErrorHandler(new AslErrorStrategy());
            parser.getInterpreter().setPredictionMode(PredictionMode.LL);
            return parser.script();
        }
    }

    /** {@code ", did you mean X?"} for the closest known name within two edits, else "". */
    static String didYouMean(String name, java.util.Collection<String> known) {
        String best = null;
        int bestDistance = 3;
        for (String k : known) {
            int d = editDistance(name.toLowerCase(java.util.Locale.ROOT), k.toLowerCase(java.util.Locale.ROOT));
            if (d < bestDistance) {
                bestDistance = d;
                best = k;
            }
        }
        return best == null ? "" : ", did you mean " + best + "?";
    }

    private static int editDistance(String a, String b) {
        int[] prev = new int[b.length() + 1];
        int[] cur = new int[b.length() + 1];
        for (int j = 0; j <= b.length(); j++) {
            prev[j] = j;
        }
        for (int i = 1; i <= a.length(); i++) {
            cur[0] = i;
            for (int j = 1; j <= b.length(); j++) {
                int sub = prev[j - 1] + (a.charAt(i - 1) == b.charAt(j - 1) ? 0 : 1);
                cur[j] = Math.min(sub, Math.min(prev[j] + 1, cur[j - 1] + 1));
            }
            int[] t = prev;
            prev = cur;
            cur = t;
        }
        return prev[b.length()];
    }

    /** Turns one parse tree into definitions, collecting semantic problems. */
    private final class Builder {
        final String source;
        final List<AslProblem> problems = new ArrayList<>();
        final TypeResolver types = new TypeResolver(classLoader, typeCache);
        /** Names an import could not resolve (simple name or alias -> the full name). */
        final Map<String, String> failedImports = new HashMap<>();
        // per action: names that are defined somewhere, and reads to check against them
        Set<String> defined;
        List<Object[]> reads;

        Builder(String source) {
            this.source = source;
        }

        void error(ParserRuleContext at, String message) {
            error(at.getStart(), message);
        }

        void error(Token at, String message) {
            problems.add(new AslProblem(source, at.getLine(), at.getCharPositionInLine() + 1,
                    AslProblem.Severity.ERROR, message));
        }

        void warning(Token at, String message) {
            problems.add(new AslProblem(source, at.getLine(), at.getCharPositionInLine() + 1,
                    AslProblem.Severity.WARNING, message));
        }

        Pos pos(ParserRuleContext ctx) {
            return pos(ctx.getStart());
        }

        Pos pos(Token t) {
            return new Pos(t.getLine(), t.getCharPositionInLine() + 1);
        }

        List<ActionDefinition> script(ScriptContext ctx) {
            for (ImportDeclContext imp : ctx.importDecl()) {
                String name = imp.qualifiedName().getText();
                String alias = imp.ident() == null ? null : imp.ident().getText();
                if (!types.addImport(name, alias)) {
                    // DIARC logs this and goes on; so does this loader: the warning says how to supply
                    // the class, and the uses of the name are not reported again
                    warning(imp.qualifiedName().getStart(), "unknown class '" + name + "' in import: "
                            + TypeResolver.missingClassAdvice(name) + "; variables of this type hold any value");
                    failedImports.put(alias != null ? alias : name.substring(name.lastIndexOf('.') + 1), name);
                }
            }
            List<ActionDefinition> defs = new ArrayList<>();
            Map<String, Token> seen = new HashMap<>();
            for (ActionDefContext a : ctx.actionDef()) {
                ActionDefinition d = action(a);
                if (d == null) {
                    continue;
                }
                String key = d.name() + "/" + d.inputs().size();
                Token first = seen.putIfAbsent(key, a.ident().getStart());
                if (first != null) {
                    error(a.ident(), "action " + d.name() + " with " + d.inputs().size()
                            + " argument(s) is defined twice in this file (first at line " + first.getLine() + ")");
                }
                defs.add(d);
            }
            return defs;
        }

        // ------------------------------------------------------------ actions

        ActionDefinition action(ActionDefContext ctx) {
            defined = new HashSet<>();
            reads = new ArrayList<>();
            defined.add("?actor");
            String name = ctx.ident().getText();
            String description = ctx.description() == null ? null
                    : AslStrings.unescape(AslStrings.stripQuotes(ctx.description().STRING().getText()));
            Set<String> roleNames = new HashSet<>();
            List<Role> returns = roles(ctx.outs, roleNames, true);
            List<Role> inputs = roles(ctx.ins, roleNames, false);
            Map<String, Double> settings = new HashMap<>();
            List<ConditionClause> conditions = new ArrayList<>();
            List<EffectSpec> effects = new ArrayList<>();
            List<String> locks = new ArrayList<>();
            List<Predicate> observes = new ArrayList<>();
            List<InterruptHook> hooks = new ArrayList<>();
            List<RecoveryField> recovery = new ArrayList<>();
            List<Stmt> body = new ArrayList<>();
            for (ItemContext item : ctx.body().item()) {
                if (item.setting() != null) {
                    setting(item.setting(), settings);
                } else if (item.conditionsBlock() != null) {
                    conditions(item.conditionsBlock(), conditions);
                } else if (item.effectsBlock() != null) {
                    for (EffectContext e : item.effectsBlock().effect()) {
                        EffectType type = effectType(e.effectKind());
                        Predicate p = predicate(e.predicate());
                        if (type != null) {
                            effects.add(new EffectSpec(type, p, observability(e.observeFlag()), false));
                        }
                    }
                } else if (item.locksDecl() != null) {
                    for (IdentContext id : item.locksDecl().ident()) {
                        locks.add(id.getText());
                    }
                } else if (item.observesDecl() != null) {
                    for (PredicateContext p : item.observesDecl().predicate()) {
                        observes.add(predicate(p));
                    }
                } else if (item.interruptsBlock() != null) {
                    for (HookContext h : item.interruptsBlock().hook()) {
                        hooks.add(hook(h));
                    }
                } else if (item.recoveryBlock() != null) {
                    for (RecoveryFieldContext f : item.recoveryBlock().recoveryField()) {
                        List<Expr> values = new ArrayList<>();
                        for (ValueContext v : f.value()) {
                            values.add(value(v));
                        }
                        recovery.add(new RecoveryField(f.ident().getText(), values));
                    }
                } else {
                    Stmt s = statement(item.statement());
                    if (s != null) {
                        body.add(s);
                    }
                }
            }
            for (Object[] read : reads) {
                String var = (String) read[0];
                if (defined.add(var)) {
                    // DIARC creates a variable where it is first used; here too, with a warning at the
                    // first use (an error with -check -strict): it is most often a misspelt name
                    warning((Token) read[1], "unknown variable " + var + " (not a role, and never declared,"
                            + " assigned or bound by a condition): it starts unbound, as in DIARC");
                }
            }
            Double timeout = settings.get("timeout");
            return new ActionDefinition(name, description, inputs, returns, settings.get("benefit"),
                    settings.get("cost"), settings.get("minurg"), settings.get("maxurg"),
                    timeout == null ? null : timeout.longValue(), conditions, effects, locks, observes, hooks,
                    recovery, new Block(body), pos(ctx));
        }

        List<Role> roles(RoleListContext list, Set<String> names, boolean returns) {
            List<Role> out = new ArrayList<>();
            if (list == null) {
                return out;
            }
            for (RoleContext r : list.role()) {
                TypeRef type = type(r.javaType());
                RoleNameContext rn = r.roleName();
                String name;
                String semType = null;
                if (rn.LVAR() != null) {
                    error(rn, "a role is named ?name, not " + rn.getText() + " (! marks local variables)");
                    continue;
                }
                if (rn.GVAR() != null) {
                    String[] parts = splitType(rn.GVAR().getText());
                    name = parts[0];
                    semType = parts[1];
                } else {
                    name = "?" + rn.getText();
                }
                if (name.equals("?actor")) {
                    if (!returns && out.isEmpty() && !names.contains("?actor")) {
                        names.add(name);
                        continue; // the implicit first role written out: same meaning
                    }
                    error(rn, "?actor is the implicit first role of every action and cannot be declared here");
                    continue;
                }
                if (!names.add(name)) {
                    error(rn, "duplicate role " + name);
                    continue;
                }
                defined.add(name);
                Expr def = r.value() == null ? null : value(r.value());
                if (type != null) {
                    out.add(new Role(name, type, semType, def));
                }
            }
            return out;
        }

        /**
         * The type of a declaration. An unknown class is a warning, not an error (DIARC logs it and
         * loads the script): the type is then Object, so the variable holds any value, and only a
         * step that really needs the class (op:newObject of it) fails, when it runs.
         */
        TypeRef type(JavaTypeContext ctx) {
            String name = ctx.qualifiedName().getText();
            Class<?> c = types.resolve(name);
            String missing = null;
            if (c == null) {
                missing = failedImports.get(name);
                if (missing == null) {
                    missing = name;
                    warning(ctx.getStart(), "unknown type '" + name + "'" + hintFor(name)
                            + "; variables of this type hold any value");
                }
                c = Object.class;
            }
            if (ctx.typeArgs() != null) {
                for (JavaTypeContext arg : ctx.typeArgs().javaType()) {
                    type(arg);
                }
            }
            int dims = ctx.LBRACK().size();
            for (int i = 0; i < dims; i++) {
                c = c.arrayType();
            }
            return missing == null ? new TypeRef(c, ctx.getText()) : new TypeRef(c, ctx.getText(), missing);
        }

        String hintFor(String name) {
            if (name.indexOf('.') >= 0) {
                return ": " + TypeResolver.missingClassAdvice(name);
            }
            if (!Character.isUpperCase(name.charAt(0))) {
                return "";
            }
            for (String pkg : HINT_PACKAGES) {
                if (types.resolve(pkg + name) != null) {
                    return " (import " + pkg + name + ", or write the full name)";
                }
            }
            return " (import it, or write its full name with the package)";
        }

        void setting(SettingContext s, Map<String, Double> settings) {
            String name = s.ident().getText();
            if (!SETTINGS.contains(name)) {
                error(s.ident(), "unknown setting '" + name + "'" + didYouMean(name, SETTINGS)
                        + " (the settings are benefit, cost, minurg, maxurg and timeout)");
                return;
            }
            double v;
            try {
                v = Double.parseDouble(stripSuffix(s.NUMBER().getText()));
            } catch (NumberFormatException e) {
                error(s.NUMBER().getSymbol(), "malformed number " + s.NUMBER().getText());
                return;
            }
            if (Double.isInfinite(v)) {
                error(s.NUMBER().getSymbol(), "number " + s.NUMBER().getText() + " is too large");
                return;
            }
            if (name.equals("timeout") && (v < 0 || v != Math.rint(v))) {
                error(s.NUMBER().getSymbol(), "timeout is a whole number of milliseconds (0 for none)");
                return;
            }
            if (settings.put(name, v) != null) {
                error(s.ident(), name + " is set twice");
            }
        }

        void conditions(ConditionsBlockContext block, List<ConditionClause> out) {
            for (ConditionItemContext item : block.conditionItem()) {
                if (item.condition() != null) {
                    ConditionContext c = item.condition();
                    ConditionType kind = conditionType(c.conditionKind());
                    ConditionAtom atom = new ConditionAtom(predicate(c.predicate()), observability(c.observeFlag()));
                    if (kind != null) {
                        out.add(new ConditionClause(kind, List.of(atom)));
                    }
                } else {
                    OrBlockContext or = item.orBlock();
                    List<ConditionContext> cs = or.condition();
                    if (cs.size() < 2) {
                        error(or, "an or block needs at least two conditions (it has " + cs.size() + ")");
                        continue;
                    }
                    ConditionType kind = null;
                    List<ConditionAtom> atoms = new ArrayList<>();
                    for (ConditionContext c : cs) {
                        ConditionType k = conditionType(c.conditionKind());
                        if (kind == null) {
                            kind = k;
                        } else if (k != null && k != kind) {
                            error(c, "an or block cannot mix " + kind.name().toLowerCase() + " and "
                                    + k.name().toLowerCase() + " conditions");
                        }
                        atoms.add(new ConditionAtom(predicate(c.predicate()), observability(c.observeFlag())));
                    }
                    if (kind != null) {
                        out.add(new ConditionClause(kind, atoms));
                    }
                }
            }
        }

        /** The kind of a condition, or null (reported) when the name is not one. */
        ConditionType conditionType(ConditionKindContext k) {
            String name = k.getText();
            switch (name) {
                case "pre":
                    return ConditionType.PRE;
                case "overall":
                    return ConditionType.OVERALL;
                case "obligation":
                    return ConditionType.OBLIGATION;
                default:
                    error(k, "unknown condition kind '" + name + "'" + didYouMean(name, CONDITION_KINDS)
                            + " (conditions are pre, overall and obligation; what an action brings about is"
                            + " written in its effects)");
                    return null;
            }
        }

        /** The type of an effect, or null (reported) when the name is not one. */
        EffectType effectType(EffectKindContext k) {
            String name = k.getText();
            switch (name) {
                case "always":
                    return EffectType.ALWAYS;
                case "success":
                    return EffectType.SUCCESS;
                case "failure":
                    return EffectType.FAILURE;
                case "nonperf":
                    return EffectType.NONPERF;
                default:
                    error(k, "unknown effect type '" + name + "'" + didYouMean(name, EFFECT_TYPES)
                            + " (the effect types are always, success, failure and nonperf)");
                    return null;
            }
        }

        Observability observability(ObserveFlagContext f) {
            if (f == null) {
                return Observability.DEFAULT;
            }
            return f.TRUE() != null || f.OBS() != null ? Observability.OBSERVE : Observability.INFER;
        }

        InterruptHook hook(HookContext h) {
            InterruptHook.Kind kind = h.hookKind().CANCEL() != null ? InterruptHook.Kind.CANCEL
                    : h.hookKind().SUSPEND() != null ? InterruptHook.Kind.SUSPEND : InterruptHook.Kind.RESUME;
            if (h.RESET() != null) {
                if (kind != InterruptHook.Kind.RESUME) {
                    error(h.RESET().getSymbol(), "reset is only allowed as the resume hook");
                }
                return new InterruptHook(kind, null, true);
            }
            Expr.Call call = call(h.call());
            if (call.kind() == CallKind.OP || call.kind() == CallKind.OBS) {
                error(h.call(), "an onInterrupt hook calls act:, tsc: or goal:, not " + call.kind().keyword() + ":");
            }
            return new InterruptHook(kind, call, false);
        }

        // ------------------------------------------------------------ statements

        Block block(BlockContext ctx) {
            List<Stmt> out = new ArrayList<>();
            for (ItemContext item : ctx.item()) {
                if (item.statement() == null) {
                    error(item, misplaced(item) + " is only allowed at the top level of an action, not inside a block");
                    continue;
                }
                Stmt s = statement(item.statement());
                if (s != null) {
                    out.add(s);
                }
            }
            return new Block(out);
        }

        String misplaced(ItemContext item) {
            if (item.setting() != null) {
                return "the setting " + item.setting().ident().getText();
            }
            if (item.conditionsBlock() != null) {
                return "conditions";
            }
            if (item.effectsBlock() != null) {
                return "effects";
            }
            if (item.locksDecl() != null) {
                return "locks";
            }
            if (item.observesDecl() != null) {
                return "observes";
            }
            if (item.interruptsBlock() != null) {
                return "onInterrupt";
            }
            return "recovery";
        }

        Stmt statement(StatementContext ctx) {
            Pos p = pos(ctx);
            if (ctx instanceof DeclStmtContext) {
                DeclarationContext d = ((DeclStmtContext) ctx).declaration();
                TypeRef type = type(d.javaType());
                String name = varName(d.variable());
                defined.add(name);
                Expr init = null;
                if (d.ASYNC() != null) {
                    init = new Expr.Async(block(d.block()), pos(d.ASYNC().getSymbol()));
                } else if (d.join() != null) {
                    init = join(d.join());
                } else if (d.call() != null) {
                    init = call(d.call());
                } else if (d.value() != null) {
                    init = value(d.value());
                }
                return type == null ? null : new Stmt.Declare(type, name, init, p);
            }
            if (ctx instanceof IfStmtContext) {
                IfStmtContext c = (IfStmtContext) ctx;
                List<Stmt.Branch> branches = new ArrayList<>();
                List<BlockContext> blocks = c.block();
                for (int i = 0; i < c.cond().size(); i++) {
                    branches.add(new Stmt.Branch(cond(c.cond(i)), block(blocks.get(i))));
                }
                Block otherwise = c.ELSE() != null ? block(blocks.get(blocks.size() - 1)) : Block.EMPTY;
                return new Stmt.If(branches, otherwise, p);
            }
            if (ctx instanceof WhileStmtContext) {
                WhileStmtContext c = (WhileStmtContext) ctx;
                return new Stmt.While(cond(c.cond()), block(c.block()), false, p);
            }
            if (ctx instanceof DoWhileStmtContext) {
                DoWhileStmtContext c = (DoWhileStmtContext) ctx;
                return new Stmt.While(cond(c.cond()), block(c.block()), true, p);
            }
            if (ctx instanceof ForStmtContext) {
                return forStmt((ForStmtContext) ctx);
            }
            if (ctx instanceof ForeachStmtContext) {
                ForeachStmtContext c = (ForeachStmtContext) ctx;
                String var = varName(c.variable());
                defined.add(var);
                return new Stmt.Foreach(var, value(c.value()), block(c.block()), p);
            }
            if (ctx instanceof TryStmtContext) {
                TryStmtContext c = (TryStmtContext) ctx;
                Block body = block(c.block(0));
                List<Stmt.Catch> catches = new ArrayList<>();
                for (CatchClauseContext cc : c.catchClause()) {
                    catches.add(catchClause(cc));
                }
                Block fin = c.FINALLY() != null ? block(c.block(1)) : null;
                if (catches.isEmpty() && fin == null) {
                    error(c.TRY().getSymbol(), "try needs a catch or a finally block");
                }
                return new Stmt.Try(body, catches, fin, p);
            }
            if (ctx instanceof ExitStmtContext) {
                ExitStmtContext c = (ExitStmtContext) ctx;
                Expr status = null;
                Expr condition = null;
                if (!c.value().isEmpty()) {
                    status = exitStatus(c.value(0));
                }
                if (c.value().size() > 1) {
                    condition = value(c.value(1));
                }
                return new Stmt.Exit(status, condition, p);
            }
            if (ctx instanceof ReturnStmtContext) {
                return new Stmt.Return(p);
            }
            if (ctx instanceof AsyncStmtContext) {
                AsyncStmtContext c = (AsyncStmtContext) ctx;
                Expr.Async a = new Expr.Async(block(c.block()), pos(c.ASYNC().getSymbol()));
                return withTargets(c.targets(), a, p, "async");
            }
            if (ctx instanceof JoinStmtContext) {
                JoinStmtContext c = (JoinStmtContext) ctx;
                return withTargets(c.targets(), join(c.join()), p, "join");
            }
            if (ctx instanceof CallStmtContext) {
                CallStmtContext c = (CallStmtContext) ctx;
                return withTargets(c.targets(), call(c.call()), p, null);
            }
            if (ctx instanceof AssignStmtContext) {
                AssignStmtContext c = (AssignStmtContext) ctx;
                String target = varName(c.variable());
                defined.add(target);
                return new Stmt.Assign(List.of(target), value(c.value()), p);
            }
            error(ctx, "statement not understood");
            return null;
        }

        Stmt withTargets(TargetsContext t, Expr value, Pos p, String singleOnly) {
            if (t == null) {
                return new Stmt.Eval(value, p);
            }
            List<String> names = new ArrayList<>();
            for (VariableContext v : t.variable()) {
                String n = varName(v);
                defined.add(n);
                names.add(n);
            }
            if (singleOnly != null && names.size() != 1) {
                error(t, singleOnly + " gives one value; assign it to one variable");
            }
            return new Stmt.Assign(names, value, p);
        }

        Stmt forStmt(ForStmtContext c) {
            String var = varName(c.forInit().variable());
            defined.add(var);
            Expr init = c.forInit().value() == null ? null : value(c.forInit().value());
            ForCondContext fc = c.forCond();
            if (!varName(fc.variable()).equals(var)) {
                error(fc.variable(), "the for condition must test the loop variable " + var);
            }
            String cmp = comparison(fc.cmpOp().getText());
            Expr bound = value(fc.value());
            ForUpdateContext u = c.forUpdate();
            if (!varName(u.variable()).equals(var)) {
                error(u.variable(), "the for update must change the loop variable " + var);
            }
            String update;
            Expr step = null;
            if (u.call() != null) {
                update = "=";
                step = call(u.call());
            } else if (u.value() != null) {
                update = u.getChild(1).getText();
                step = value(u.value());
            } else {
                update = u.getChild(1).getText();
            }
            return new Stmt.For(var, init, cmp, bound, update, step, block(c.block()), pos(c));
        }

        Stmt.Catch catchClause(CatchClauseContext cc) {
            String status = null;
            if (cc.ident() != null) {
                String written = cc.ident().getText();
                ActionStatus s = ActionStatus.byName(written); // any case: catch(fail_preconditions)
                if (s == null) {
                    // DIARC reads an unknown status as none and takes every failure here; so does
                    // this loader, with a warning (an error with -check -strict)
                    warning(cc.ident().getStart(), "unknown action status '" + written + "' in catch"
                            + didYouMean(written, STATUS_NAMES) + " (expected FAIL, FAIL_PRECONDITIONS, ...);"
                            + " this catch takes every failure, as in DIARC");
                } else if (!s.isFailure() && s != ActionStatus.CANCEL) {
                    error(cc.ident(), "catch(" + written + ") never runs: only failures (and CANCEL) are caught");
                } else {
                    status = s.name();
                }
            }
            String var = null;
            if (cc.variable() != null) {
                var = varName(cc.variable());
                defined.add(var);
            }
            return new Stmt.Catch(status, var, block(cc.block()), pos(cc));
        }

        Expr exitStatus(ValueContext v) {
            if (v instanceof NameValueContext) {
                String s = v.getText();
                ActionStatus status = ActionStatus.byName(s); // any case: exit(fail)
                if (status == null) {
                    error(v, "unknown action status '" + s + "' in exit" + didYouMean(s, STATUS_NAMES)
                            + " (expected SUCCESS, FAIL, FAIL_PRECONDITIONS, ...)");
                    return new Expr.Literal(new Symbol(s));
                }
                return new Expr.Literal(new Symbol(status.name()));
            }
            if (v instanceof VarValueContext) {
                return value(v);
            }
            error(v, "exit takes an action status such as FAIL_PRECONDITIONS, or a variable holding one");
            return value(v);
        }

        String comparison(String op) {
            switch (op) {
                case "<":
                case "lt":
                    return "lt";
                case "<=":
                case "le":
                case "leq":
                    return "le";
                case ">":
                case "gt":
                    return "gt";
                case ">=":
                case "ge":
                case "geq":
                    return "ge";
                default:
                    return op; // == and !=
            }
        }

        // ------------------------------------------------------------ expressions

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

        Expr unary(UnaryCondContext u) {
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
            return read(u.variable());
        }

        Expr.Join join(JoinContext j) {
            Expr id = value(j.value(0));
            Expr timeout = j.value().size() > 1 ? value(j.value(1)) : null;
            return new Expr.Join(id, timeout, pos(j));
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
                error(a, "an operator call op: takes no actor prefix");
            }
            String name;
            if (c.callName().variable() != null) {
                // goal:!state / obs:?p: the variable holds the predicate to pursue or observe
                VariableContext nv = c.callName().variable();
                name = varName(nv);
                reads.add(new Object[] {name, nv.getStart()});
                if (kind != CallKind.GOAL && kind != CallKind.OBS) {
                    error(nv, "the name of an " + kind.keyword() + ": call cannot be a variable"
                            + " (a predicate held in a variable is pursued with goal:" + name + ")");
                } else if (!c.value().isEmpty()) {
                    error(c.value(0), kind.keyword() + ":" + name + " takes no arguments: " + name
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
                warning(c.callName().getStart(), "unknown operator op:" + name + " (the step will fail with FAIL_NOTFOUND)");
            }
            if ((kind == CallKind.GOAL || kind == CallKind.OBS)) {
                // the arguments of a goal or observation are predicate arguments: free variables allowed
                for (ValueContext v : c.value()) {
                    declareFree(v);
                }
            }
            return new Expr.Call(kind, actor, name, args, pos(c.callKind()));
        }

        /** Variables inside goal:/obs: arguments may be free (bound by the goal's solution). */
        void declareFree(ValueContext v) {
            if (v instanceof VarValueContext) {
                defined.add(varName(((VarValueContext) v).variable()));
            }
        }

        Expr value(ValueContext v) {
            if (v instanceof TermValueContext) {
                return new Expr.TermValue(term((TermValueContext) v));
            }
            if (v instanceof VarValueContext) {
                return read(((VarValueContext) v).variable());
            }
            if (v instanceof NumberValueContext) {
                return new Expr.Literal(number(((NumberValueContext) v).NUMBER().getSymbol()));
            }
            if (v instanceof StringValueContext) {
                return new Expr.Text(AslStrings.stripQuotes(((StringValueContext) v).STRING().getText()));
            }
            if (v instanceof TrueValueContext) {
                return new Expr.Literal(Boolean.TRUE);
            }
            if (v instanceof FalseValueContext) {
                return new Expr.Literal(Boolean.FALSE);
            }
            if (v instanceof TypedValueContext) {
                TypedValueContext t = (TypedValueContext) v;
                return new Expr.Literal(new Symbol(t.ident(0).getText(), t.ident(1).getText()));
            }
            return new Expr.Literal(new Symbol(v.getText()));
        }

        Expr read(VariableContext v) {
            return readToken(v.getStart(), v.getText());
        }

        Expr readToken(Token at, String text) {
            String name = splitType(text)[0];
            reads.add(new Object[] {name, at});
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
                        error(t, "number " + text + " is too large for a float");
                        return 0f;
                    }
                    return f;
                }
                if (last == 'd' || digits.contains(".") || digits.contains("e") || digits.contains("E")) {
                    double d = Double.parseDouble(digits);
                    if (Double.isInfinite(d)) {
                        error(t, "number " + text + " is too large for a double");
                        return 0.0;
                    }
                    return d;
                }
                long l = Long.parseLong(digits);
                return l >= Integer.MIN_VALUE && l <= Integer.MAX_VALUE ? (Object) (int) l : (Object) l;
            } catch (NumberFormatException e) {
                error(t, "number " + text + " is malformed or too large (a long holds at most 19 digits)");
                return 0;
            }
        }

        String stripSuffix(String text) {
            char last = Character.toLowerCase(text.charAt(text.length() - 1));
            return last == 'l' || last == 'f' || last == 'd' ? text.substring(0, text.length() - 1) : text;
        }

        // ------------------------------------------------------------ predicates

        Predicate predicate(PredicateContext p) {
            String name = p.ident().getText();
            List<Symbol> args = new ArrayList<>();
            for (ValueContext v : p.value()) {
                args.add(symbol(v));
            }
            Predicate pred = new Predicate(name, args);
            return p.TILDE() != null ? new Predicate("not", pred) : pred;
        }

        Predicate term(TermValueContext t) {
            List<Symbol> args = new ArrayList<>();
            for (ValueContext v : t.value()) {
                args.add(symbol(v));
            }
            Predicate pred = new Predicate(t.ident().getText(), args);
            return t.TILDE() != null ? new Predicate("not", pred) : pred;
        }

        /** A value inside a predicate: variables are FOL variables (free when unbound). */
        Symbol symbol(ValueContext v) {
            if (v instanceof TermValueContext) {
                return term((TermValueContext) v);
            }
            if (v instanceof VarValueContext) {
                String[] parts = splitType(v.getText());
                defined.add(parts[0]);
                return new Variable(parts[0], parts[1]);
            }
            if (v instanceof NumberValueContext) {
                Object n = number(((NumberValueContext) v).NUMBER().getSymbol());
                return new Symbol(n.toString());
            }
            if (v instanceof StringValueContext) {
                return new Symbol(AslStrings.unescape(AslStrings.stripQuotes(v.getText())));
            }
            if (v instanceof TypedValueContext) {
                TypedValueContext t = (TypedValueContext) v;
                return new Symbol(t.ident(0).getText(), t.ident(1).getText());
            }
            String text = v.getText();
            char first = text.charAt(0);
            if ((Character.isUpperCase(first) || first == '_') && text.indexOf('.') < 0) {
                return new Variable(text); // Prolog convention: a capitalised name is a variable
            }
            return new Symbol(text);
        }

        String varName(VariableContext v) {
            return splitType(v.getText())[0];
        }

        /** {@code ?obj:physobj} -> {"?obj", "physobj"}; no type -> {name, null}. */
        String[] splitType(String text) {
            int colon = text.indexOf(':');
            return colon < 0 ? new String[] {text, null}
                    : new String[] {text.substring(0, colon), text.substring(colon + 1)};
        }
    }
}
