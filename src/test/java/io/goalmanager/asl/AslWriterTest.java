package io.goalmanager.asl;

import io.goalmanager.asl.ast.ActionDefinition;
import io.goalmanager.asl.ast.Block;
import io.goalmanager.asl.ast.CallKind;
import io.goalmanager.asl.ast.ConditionClause;
import io.goalmanager.asl.ast.Expr;
import io.goalmanager.asl.ast.Pos;
import io.goalmanager.asl.ast.Stmt;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestFactory;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;

import static io.goalmanager.asl.AslTestSupport.CONFORMANCE;
import static io.goalmanager.asl.AslTestSupport.RESOURCES;
import static io.goalmanager.asl.AslTestSupport.SCRIPTS;
import static io.goalmanager.asl.AslTestSupport.aslFiles;
import static io.goalmanager.asl.AslTestSupport.loadOk;
import static io.goalmanager.asl.AslTestSupport.loadableConformanceCases;
import static io.goalmanager.asl.AslTestSupport.single;
import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

/** AslWriter: written text loads back to equal definitions, and reads well. */
class AslWriterTest {

    /** Load, write, load again: equal definitions, and writing again gives the same text. */
    static void assertRoundTrip(Path file) {
        AslLoader loader = new AslLoader();
        LoadResult first = loader.load(file);
        assertThat(first.errors()).as("%s must load", file).isEmpty();
        assertThat(first.definitions()).as("%s defines actions", file).isNotEmpty();
        String text = AslWriter.writeFile(first.definitions());
        LoadResult second = loader.load(text, file + " (written)");
        assertThat(second.errors()).as("written text of %s:\n%s", file, text).isEmpty();
        assertThat(second.definitions()).as("written text of %s:\n%s", file, text).isEqualTo(first.definitions());
        assertThat(AslWriter.writeFile(second.definitions())).isEqualTo(text);
    }

    private static Stream<DynamicTest> roundTrips(List<Path> files) {
        return files.stream().map(f -> DynamicTest.dynamicTest(f.toString(), () -> assertRoundTrip(f)));
    }

    @TestFactory
    Stream<DynamicTest> everyConformanceCaseRoundTrips() {
        return roundTrips(loadableConformanceCases());
    }

    @Test
    void theConformanceCasesAreThere() {
        assumeTrue(Files.isDirectory(CONFORMANCE), "no conformance cases next to this checkout");
        assertThat(loadableConformanceCases()).hasSizeGreaterThanOrEqualTo(44);
    }

    @TestFactory
    Stream<DynamicTest> everyTestScriptRoundTrips() {
        List<Path> files = aslFiles(RESOURCES).stream()
                .filter(p -> !p.startsWith(RESOURCES.resolve("errors")))
                .toList();
        assertThat(files).extracting(p -> p.getFileName().toString()).contains("constructs.asl", "fleet.asl");
        return roundTrips(files);
    }

    @TestFactory
    Stream<DynamicTest> everyShippedScriptRoundTrips() {
        return roundTrips(aslFiles(SCRIPTS));
    }

    @Test
    void writesASmallDefinitionReadably() {
        String source = String.join("\n",
                "(java.lang.String ?r) = greet[\"says hello\"](Symbol ?who, int ?times = 2) {",
                "  cost = 1.5;",
                "  conditions : { pre : near(?actor, ?who); or : { pre true : awake(?who); pre false : listening(?who); } }",
                "  effects : { success : greeted(?actor, ?who); }",
                "  for (!i = 0; !i lt ?times; !i++) { op:log(\"info\", \"hello ?who\"); }",
                "  ?r = op:newObject(\"java.lang.String\", \"done\");",
                "}");
        String expected = String.join("\n",
                "(java.lang.String ?r) = greet[\"says hello\"](Symbol ?who, int ?times = 2) {",
                "    cost = 1.5;",
                "    conditions : {",
                "        pre : near(?actor,?who);",
                "        or : {",
                "            pre obs : awake(?who);",
                "            pre infer : listening(?who);",
                "        }",
                "    }",
                "    effects : {",
                "        success : greeted(?actor,?who);",
                "    }",
                "",
                "    for (!i = 0; !i lt ?times; !i++) {",
                "        op:log(\"info\", \"hello ?who\");",
                "    }",
                "    ?r = op:newObject(\"java.lang.String\", \"done\");",
                "}",
                "");
        assertThat(AslWriter.write(single(source))).isEqualTo(expected);
    }

    @Test
    void aTypeWhoseClassIsMissingIsWrittenByTheNameItHad() {
        ActionDefinition d = single("import javax.vecmath.Point3d;\n() = n(Point3d ?at) {\n  javax.vecmath.Quat4d[] !q;\n"
                + "  List !l;\n}\n");
        String text = AslWriter.write(d);
        assertThat(text).contains("(javax.vecmath.Point3d ?at)", "javax.vecmath.Quat4d[] !q;", "List !l;");
        assertThat(single(text)).isEqualTo(d);
    }

    @Test
    void numbersKeepTheirJavaType() {
        ActionDefinition d = single("() = n() { !a = 3; !b = 3l; !c = 2.5f; !d = 2.0; !e = 2d; !f = 1e3; !g = 2147483648; !h = -0.5; }");
        String text = AslWriter.write(d);
        assertThat(text).contains("!a = 3;", "!b = 3l;", "!c = 2.5f;", "!d = 2.0;", "!e = 2.0;", "!f = 1000.0;",
                "!g = 2147483648l;", "!h = -0.5;");
        List<Object> values = single(text).body().statements().stream()
                .map(s -> ((Expr.Literal) ((Stmt.Assign) s).value()).value()).toList();
        assertThat(values).containsExactly(3, 3L, 2.5f, 2.0, 2.0, 1000.0, 2147483648L, -0.5);
    }

    @Test
    void stringsAreWrittenExactlyAsTheyWereWritten() {
        String raw = "a \\\"q\\\" \\\\ \\?x \\!y ?actor\\n";
        ActionDefinition d = single("() = s() { op:log(\"info\", \"" + raw + "\"); }");
        assertThat(AslWriter.write(d)).contains("op:log(\"info\", \"" + raw + "\");");
        Expr.Call log = (Expr.Call) ((Stmt.Eval) d.body().statements().get(0)).expr();
        assertThat(log.args().get(1)).isEqualTo(new Expr.Text(raw));
    }

    @Test
    void predicateConstantsThatWouldReadBackDifferentlyAreQuoted() {
        ActionDefinition d = single("() = q() { conditions : { pre : at(\"Kitchen\", \"hall way\", \"3\", \"1e5\", \"?x\", "
                + "X, _, 42, -1.5, cup:physobj, java.lang.Integer, \"\", \"true\", true, \"a\\\"b\"); } }");
        String text = AslWriter.write(d);
        assertThat(text).contains("pre : at(\"Kitchen\",\"hall way\",3,\"1e5\",\"?x\",X,_,42,-1.5,cup:physobj,"
                + "java.lang.Integer,\"\",true,true,\"a\\\"b\");");
        Predicate p = single(text).conditions().get(0).options().get(0).predicate();
        assertThat(p.getArgs().get(0)).isEqualTo(new Symbol("Kitchen")).isNotInstanceOf(Variable.class);
        assertThat(p.getArgs().get(5)).isEqualTo(new Variable("X"));
        assertThat(p.getArgs().get(6)).isEqualTo(new Variable("_"));
        assertThat(p.getArgs().get(9)).isEqualTo(new Symbol("cup", "physobj"));
        assertThat(p.getArgs().get(14)).isEqualTo(new Symbol("a\"b"));
        assertThat(single(text)).isEqualTo(d);
    }

    @Test
    void nestedBooleanOperatorsKeepTheirGrouping() {
        ActionDefinition d = single("() = b() { if (op:a() || (op:b() || op:c())) { } "
                + "if ((op:a() && op:b()) && op:c()) { } if (~(op:a() && ~op:b()) || ~~true) { } }");
        String text = AslWriter.write(d);
        assertThat(text).contains("if (op:a() || (op:b() || op:c()))", "if ((op:a() && op:b()) && op:c())",
                "if (~(op:a() && ~op:b()) || ~~true)");
        Stmt.If first = (Stmt.If) d.body().statements().get(0);
        assertThat(first.branches().get(0).condition()).isInstanceOfSatisfying(Expr.Or.class,
                or -> assertThat(or.operands().get(1)).isInstanceOf(Expr.Or.class));
        assertThat(single(text)).isEqualTo(d);
    }

    @Test
    void typesAreWrittenByTheirResolvedClass() {
        ActionDefinition d = single("import java.lang.String as MyStr;\n() = t(MyStr ?s) { int[] !a; java.util.Map.Entry !e; "
                + "edu.tufts.hrilab.fol.Symbol !sym; com.action.ActionStatus !st; Integer !n; java.lang.Object[][] !grid; }");
        assertThat(AslWriter.write(d)).contains("() = t(java.lang.String ?s)", "int[] !a;", "java.util.Map$Entry !e;",
                "Symbol !sym;", "ActionStatus !st;", "java.lang.Integer !n;", "java.lang.Object[][] !grid;");
    }

    @Test
    void aGoalHeldInAVariableIsWrittenWithoutParentheses() {
        ActionDefinition d = single("() = g(Predicate ?state) { goal:?state; obs:?state(); }");
        assertThat(AslWriter.write(d)).contains("    goal:?state;\n", "    obs:?state;\n");
    }

    @Test
    void writeFileSeparatesDefinitionsByABlankLine() {
        List<ActionDefinition> defs = loadOk("() = a() { op:sleep(1); }\n() = b() { op:sleep(2); }");
        assertThat(AslWriter.writeFile(defs))
                .isEqualTo("() = a() {\n    op:sleep(1);\n}\n\n() = b() {\n    op:sleep(2);\n}\n");
        assertThat(AslWriter.writeFile(List.of())).isEmpty();
    }

    @Test
    void writeSymbolUsesTheLoadersReadingRules() {
        assertThat(AslWriter.writeSymbol(new Predicate("on", new Symbol("Mug"), new Variable("?x", "physobj"),
                new Term("not", new Predicate("p"))))).isEqualTo("on(\"Mug\",?x:physobj,not(p()))");
    }

    @Test
    void refusesWhatAslCannotSay() {
        Expr.Call inner = new Expr.Call(CallKind.OP, null, "size", List.of(), Pos.NONE);
        Expr.Call outer = new Expr.Call(CallKind.ACT, null, "go", List.of(inner), Pos.NONE);
        assertThatThrownBy(() -> AslWriter.write(definitionWith(new Stmt.Eval(outer, Pos.NONE))))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("calls cannot be arguments");
        Stmt nan = new Stmt.Assign(List.of("!x"), new Expr.Literal(Double.NaN), Pos.NONE);
        assertThatThrownBy(() -> AslWriter.write(definitionWith(nan)))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("NaN");
        Stmt badTarget = new Stmt.Assign(List.of("x"), new Expr.Literal(1), Pos.NONE);
        assertThatThrownBy(() -> AslWriter.write(definitionWith(badTarget)))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("'x'");
    }

    private static ActionDefinition definitionWith(Stmt s) {
        return new ActionDefinition("hand", null, List.of(), List.of(), null, null, null, null, null,
                List.<ConditionClause>of(), List.of(), List.of(), List.of(), List.of(), List.of(),
                new Block(List.of(s)), Pos.NONE);
    }
}
