package io.goalmanager.asl;

import io.goalmanager.asl.ast.ActionDefinition;
import io.goalmanager.asl.ast.CallKind;
import io.goalmanager.asl.ast.Expr;
import io.goalmanager.asl.ast.InterruptHook;
import io.goalmanager.asl.ast.Pos;
import io.goalmanager.asl.ast.RecoveryField;
import io.goalmanager.asl.ast.Role;
import io.goalmanager.asl.ast.Stmt;
import io.goalmanager.fol.Symbol;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestFactory;

import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;

import static io.goalmanager.asl.AslTestSupport.RESOURCES;
import static io.goalmanager.asl.AslTestSupport.aslFiles;
import static io.goalmanager.asl.AslTestSupport.load;
import static org.assertj.core.api.Assertions.assertThat;

/**
 * The syntax of today's public DIARC scripts loads unchanged. The scripts under
 * {@code asl/dialect/} are our own, written in the forms found in the DIARC library.
 */
class DiarcDialectTest {
    private static final Path DIALECT = RESOURCES.resolve("dialect");

    private static List<ActionDefinition> defs(String file) {
        LoadResult r = new AslLoader().load(DIALECT.resolve(file));
        assertThat(r.errors()).as(file).isEmpty();
        return r.definitions();
    }

    private static ActionDefinition action(String file, String name) {
        return defs(file).stream().filter(d -> d.name().equals(name)).findFirst().orElseThrow();
    }

    @TestFactory
    Stream<DynamicTest> everyDialectScriptLoadsWithoutProblems() {
        List<Path> files = aslFiles(DIALECT);
        assertThat(files).hasSizeGreaterThanOrEqualTo(5);
        return files.stream().map(f -> DynamicTest.dynamicTest(f.getFileName().toString(), () -> {
            LoadResult r = new AslLoader().load(f);
            assertThat(r.problems()).isEmpty();
            assertThat(r.definitions()).isNotEmpty();
        }));
    }

    @Test
    void aTypedActorAsFirstRoleAndDeclarationsAmongTheOtherItems() {
        ActionDefinition d = action("fleet.asl", "stockShelf");
        assertThat(d.inputs()).extracting(Role::name).containsExactly("?thing", "?shelf");
        assertThat(d.inputs()).extracting(Role::semanticType).containsExactly("physobj", "area");
        assertThat(d.effects()).hasSize(3);
        assertThat(d.body().statements()).anySatisfy(s -> assertThat(s).isInstanceOfSatisfying(Stmt.Declare.class,
                decl -> assertThat(decl.name()).isEqualTo("?self")));
        assertThat(d.body().statements()).anySatisfy(s -> assertThat(s).isInstanceOfSatisfying(Stmt.Declare.class,
                decl -> assertThat(decl.init()).isEqualTo(new Expr.Literal(-1))));
    }

    @Test
    void aGoalHeldInAVariable() {
        List<Stmt> body = action("primitives.asl", "reachState").body().statements();
        Expr.Call goal = (Expr.Call) ((Stmt.Eval) body.get(body.size() - 1)).expr();
        assertThat(goal.kind()).isEqualTo(CallKind.GOAL);
        assertThat(goal.name()).isEqualTo("!state");
        assertThat(goal.args()).isEmpty();
    }

    @Test
    void parenthesisedTargetsOnTscAndOperatorSymbolCalls() {
        List<Stmt> body = action("primitives.asl", "countDown").body().statements();
        assertThat(body.get(1)).isEqualTo(new Stmt.Assign(List.of("!left"),
                new Expr.Call(CallKind.ACT, null, "pendingCount", List.of(), Pos.NONE), Pos.NONE));
        Expr.Call minus = (Expr.Call) ((Stmt.Assign) body.get(2)).value();
        assertThat(minus.name()).isEqualTo("-");
        Expr.Call newObject = (Expr.Call) ((Stmt.Assign) body.get(4)).value();
        assertThat(newObject.args().get(0)).isEqualTo(new Expr.Literal(new Symbol("java.lang.Integer")));
    }

    @Test
    void interruptHooksWithTscActorPrefixesAndReset() {
        assertThat(action("interrupts.asl", "guide").hooks()).extracting(InterruptHook::kind).containsExactly(
                InterruptHook.Kind.CANCEL, InterruptHook.Kind.SUSPEND, InterruptHook.Kind.RESUME);
        assertThat(action("interrupts.asl", "guide").hooks()).allSatisfy(h -> assertThat(h.call().kind()).isEqualTo(CallKind.TSC));
        List<InterruptHook> patrol = action("interrupts.asl", "patrol").hooks();
        assertThat(patrol.get(0).call().actor()).isEqualTo(new Expr.Var("?actor"));
        assertThat(patrol.get(1).reset()).isTrue();
    }

    @Test
    void recoveryPolicies() {
        assertThat(action("fleet.asl", "recoverFromDrop").recovery()).extracting(RecoveryField::name)
                .containsExactly("failureReasons", "actionStatuses");
        assertThat(action("fleet.asl", "retryPolicy").recovery().get(0).values()).hasSize(1);
    }

    @Test
    void anExplicitActorRoleIsTheImplicitOne() {
        assertThat(action("arm_motion.asl", "handTo").signature()).isEqualTo("handTo(?actor,?receiver,?item)");
    }

    @Test
    void diarcCoreTypesResolveToTheirCounterpartsHere() {
        LoadResult r = load("import edu.tufts.hrilab.fol.Symbol;\n"
                + "import edu.tufts.hrilab.action.justification.Justification;\n"
                + "() = tell(Symbol ?who, edu.tufts.hrilab.action.goal.GoalStatus ?g) {\n"
                + "    edu.tufts.hrilab.action.justification.ConditionJustification !why;\n"
                + "    Justification !because;\n"
                + "    edu.tufts.hrilab.action.ActionStatus !s;\n"
                + "    edu.tufts.hrilab.action.db.ActionDBEntry !entry;\n"
                + "    com.fol.Constant !c;\n"
                + "    !why = act:explain(?who);\n}\n");
        assertThat(r.problems()).isEmpty();
        ActionDefinition d = r.definitions().get(0);
        assertThat(d.inputs()).extracting(role -> (Object) role.type().type())
                .containsExactly(Symbol.class, io.goalmanager.goal.GoalStatus.class);
        assertThat(d.body().statements().subList(0, 5)).extracting(st -> (Object) ((Stmt.Declare) st).type().type())
                .containsExactly(io.goalmanager.fol.Justification.class, io.goalmanager.fol.Justification.class,
                        io.goalmanager.action.ActionStatus.class, io.goalmanager.db.ActionEntry.class, Symbol.class);
    }
}
