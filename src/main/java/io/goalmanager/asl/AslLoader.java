package io.goalmanager.asl;

import io.goalmanager.asl.ASLParser.ScriptContext;
import io.goalmanager.asl.ast.ActionDefinition;
import org.antlr.v4.runtime.BailErrorStrategy;
import org.antlr.v4.runtime.CharStreams;
import org.antlr.v4.runtime.CommonTokenStream;
import org.antlr.v4.runtime.atn.PredictionMode;
import org.antlr.v4.runtime.misc.ParseCancellationException;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.List;
import java.util.Map;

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
 *
 * <p>This class parses; the parse tree becomes definitions through {@link DefinitionBuilder},
 * {@link StatementBuilder}, {@link ExpressionBuilder} and {@link TypeBuilder}, which share a
 * {@link LoadContext} per file.
 */
public final class AslLoader {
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
        LoadContext ctx = new LoadContext(source);
        ctx.problems.addAll(syntax.problems()); // warnings: a ';' taken as written before a '}'
        TypeBuilder types = new TypeBuilder(ctx, classLoader, typeCache);
        ExpressionBuilder exprs = new ExpressionBuilder(ctx, knownOperator);
        StatementBuilder statements = new StatementBuilder(ctx, types, exprs);
        List<ActionDefinition> defs = new DefinitionBuilder(ctx, types, exprs, statements).script(tree);
        ctx.problems.sort(Comparator.comparingInt(AslProblem::line).thenComparingInt(AslProblem::column));
        boolean error = ctx.problems.stream().anyMatch(AslProblem::isError);
        return new LoadResult(source, error ? List.of() : defs, ctx.problems);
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
}
