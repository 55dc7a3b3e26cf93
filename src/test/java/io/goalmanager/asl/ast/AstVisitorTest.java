package io.goalmanager.asl.ast;

import io.goalmanager.fol.Predicate;
import org.junit.jupiter.api.Test;

import java.lang.reflect.Constructor;
import java.lang.reflect.Method;
import java.lang.reflect.Modifier;
import java.lang.reflect.Proxy;
import java.lang.reflect.RecordComponent;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * The visitors over the sealed statement and expression types are what makes a forgotten
 * construct a compile error in every consumer: one abstract method per permitted record, none
 * with a default (a default would be a silent fallback), and each record's {@code accept} calls
 * its own method.
 */
class AstVisitorTest {

    @Test
    void theStatementVisitorHasOneAbstractMethodPerKindOfStatement() {
        assertOneAbstractMethodPerKind(Stmt.class, Stmt.Visitor.class);
    }

    @Test
    void theExpressionVisitorHasOneAbstractMethodPerKindOfExpression() {
        assertOneAbstractMethodPerKind(Expr.class, Expr.Visitor.class);
    }

    @Test
    @SuppressWarnings("unchecked") // the recorder is a raw proxy of the visitor
    void everyStatementCallsItsOwnVisitMethod() throws Exception {
        for (Class<?> kind : Stmt.class.getPermittedSubclasses()) {
            Stmt s = (Stmt) instance(kind);
            assertThat(s.accept(recorder(Stmt.Visitor.class))).as(kind.getSimpleName()).isEqualTo("visit" + kind.getSimpleName());
        }
    }

    @Test
    @SuppressWarnings("unchecked") // the recorder is a raw proxy of the visitor
    void everyExpressionCallsItsOwnVisitMethod() throws Exception {
        for (Class<?> kind : Expr.class.getPermittedSubclasses()) {
            Expr e = (Expr) instance(kind);
            assertThat(e.accept(recorder(Expr.Visitor.class))).as(kind.getSimpleName()).isEqualTo("visit" + kind.getSimpleName());
        }
    }

    @Test
    void theWalkerGoesIntoEveryPartOfEveryConstruct() {
        Expr.Call inAsync = call("inAsync");
        Block body = new Block(List.of(
                new Stmt.Eval(call("eval"), Pos.NONE),
                new Stmt.Assign(List.of("!a"), call("assign"), Pos.NONE),
                new Stmt.Declare(TypeRef.OBJECT, "!d", call("declare"), Pos.NONE),
                new Stmt.If(List.of(new Stmt.Branch(new Expr.Not(call("ifCondition")), block(call("ifBody")))),
                        block(call("otherwise")), Pos.NONE),
                new Stmt.While(new Expr.And(List.of(call("whileCondition"))), block(call("whileBody")), false, Pos.NONE),
                new Stmt.For("!i", call("forInit"), "lt", call("forBound"), "=", call("forStep"), block(call("forBody")), Pos.NONE),
                new Stmt.Foreach("!x", call("collection"), block(call("foreachBody")), Pos.NONE),
                new Stmt.Try(block(call("tryBody")), List.of(new Stmt.Catch(null, "!e", block(call("catchBody")), Pos.NONE)),
                        block(call("finallyBody")), Pos.NONE),
                new Stmt.Exit(call("exitStatus"), new Expr.Or(List.of(call("exitCondition"))), Pos.NONE),
                new Stmt.Return(Pos.NONE),
                new Stmt.Eval(new Expr.Async(new Block(List.of(new Stmt.Eval(inAsync, Pos.NONE))), Pos.NONE), Pos.NONE),
                new Stmt.Eval(new Expr.Join(call("joinId"), call("joinTimeout"), Pos.NONE), Pos.NONE),
                new Stmt.Eval(new Expr.Call(CallKind.ACT, call("actor"), "outer", List.of(call("argument")), Pos.NONE), Pos.NONE)));
        List<String> seen = new ArrayList<>();
        new TreeWalker() {
            @Override
            public Void visitCall(Expr.Call c) {
                seen.add(c.name());
                return super.visitCall(c);
            }
        }.walk(body);
        assertThat(seen).containsExactly("eval", "assign", "declare", "ifCondition", "ifBody", "otherwise",
                "whileCondition", "whileBody", "forInit", "forBound", "forStep", "forBody", "collection", "foreachBody",
                "tryBody", "catchBody", "finallyBody", "exitStatus", "exitCondition", "inAsync", "joinId", "joinTimeout",
                "outer", "actor", "argument");
    }

    private static Expr.Call call(String name) {
        return new Expr.Call(CallKind.ACT, null, name, List.of(), Pos.NONE);
    }

    private static Block block(Expr.Call call) {
        return new Block(List.of(new Stmt.Eval(call, Pos.NONE)));
    }

    private static void assertOneAbstractMethodPerKind(Class<?> sealed, Class<?> visitor) {
        assertThat(sealed.isSealed()).isTrue();
        List<Method> methods = Arrays.stream(visitor.getDeclaredMethods()).filter(m -> !m.isSynthetic()).toList();
        assertThat(methods).allSatisfy(m -> {
            assertThat(m.isDefault()).as(m.getName() + " has a default").isFalse();
            assertThat(Modifier.isAbstract(m.getModifiers())).as(m.getName()).isTrue();
        });
        Class<?>[] kinds = sealed.getPermittedSubclasses();
        assertThat(methods).hasSameSizeAs(kinds);
        for (Class<?> kind : kinds) {
            assertThat(methods).as("a visit method for " + kind.getSimpleName())
                    .anyMatch(m -> m.getName().equals("visit" + kind.getSimpleName())
                            && Arrays.equals(m.getParameterTypes(), new Class<?>[] {kind}));
        }
    }

    /** A visitor whose every method answers with its own name. */
    @SuppressWarnings("unchecked")
    private static <V> V recorder(Class<V> visitor) {
        return (V) Proxy.newProxyInstance(visitor.getClassLoader(), new Class<?>[] {visitor},
                (proxy, method, args) -> method.getName());
    }

    /** A record of {@code kind} built from plain values for its components. */
    private static Object instance(Class<?> kind) throws Exception {
        RecordComponent[] parts = kind.getRecordComponents();
        Class<?>[] types = new Class<?>[parts.length];
        Object[] values = new Object[parts.length];
        for (int i = 0; i < parts.length; i++) {
            types[i] = parts[i].getType();
            values[i] = plain(types[i]);
        }
        Constructor<?> c = kind.getDeclaredConstructor(types);
        return c.newInstance(values);
    }

    private static Object plain(Class<?> t) {
        if (t == List.class) {
            return List.of();
        }
        if (t == Block.class) {
            return Block.EMPTY;
        }
        if (t == Pos.class) {
            return Pos.NONE;
        }
        if (t == String.class) {
            return "!x";
        }
        if (t == boolean.class) {
            return false;
        }
        if (t == Expr.class) {
            return new Expr.Literal(1);
        }
        if (t == CallKind.class) {
            return CallKind.ACT;
        }
        if (t == TypeRef.class) {
            return TypeRef.OBJECT;
        }
        if (t.isAssignableFrom(Predicate.class)) {
            return new Predicate("p");
        }
        return 1; // Object: a literal's value
    }
}
