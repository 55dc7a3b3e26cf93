package io.goalmanager.asl.ast;

import java.util.List;

/**
 * Statements of an action body. Every statement knows its position in the script.
 *
 * <p>Code that handles every kind of statement implements {@link Visitor}: a new kind of
 * statement adds a method there, and every consumer that does not handle it stops compiling.
 */
public sealed interface Stmt permits Stmt.Eval, Stmt.Assign, Stmt.Declare, Stmt.If, Stmt.While,
        Stmt.For, Stmt.Foreach, Stmt.Try, Stmt.Exit, Stmt.Return {

    Pos pos();

    /** Calls the method of {@code visitor} for this kind of statement. */
    <R> R accept(Visitor<R> visitor);

    /**
     * One method per kind of statement, none with a default: a consumer that implements this
     * interface handles every statement the language has.
     *
     * @param <R> what a visit gives
     */
    interface Visitor<R> {
        R visitEval(Eval s);

        R visitAssign(Assign s);

        R visitDeclare(Declare s);

        R visitIf(If s);

        R visitWhile(While s);

        R visitFor(For s);

        R visitForeach(Foreach s);

        R visitTry(Try s);

        R visitExit(Exit s);

        R visitReturn(Return s);
    }

    /** A call (or async/join) whose result, if any, is dropped. */
    record Eval(Expr expr, Pos pos) implements Stmt {
        @Override
        public <R> R accept(Visitor<R> visitor) {
            return visitor.visitEval(this);
        }
    }

    /** {@code target = value;} or {@code (t1, t2) = call;} (return values copied in order). */
    record Assign(List<String> targets, Expr value, Pos pos) implements Stmt {
        public Assign {
            targets = List.copyOf(targets);
        }

        @Override
        public <R> R accept(Visitor<R> visitor) {
            return visitor.visitAssign(this);
        }
    }

    /** {@code Type !x [= value];}: declares a local (or role-like {@code ?x}) variable. */
    record Declare(TypeRef type, String name, Expr init, Pos pos) implements Stmt {
        @Override
        public <R> R accept(Visitor<R> visitor) {
            return visitor.visitDeclare(this);
        }
    }

    /** {@code if (c) {..} elseif (c) {..} else {..}}; {@code otherwise} is empty without else. */
    record If(List<Branch> branches, Block otherwise, Pos pos) implements Stmt {
        public If {
            branches = List.copyOf(branches);
        }

        @Override
        public <R> R accept(Visitor<R> visitor) {
            return visitor.visitIf(this);
        }
    }

    /** One {@code if}/{@code elseif} branch. */
    record Branch(Expr condition, Block body) {
    }

    /** {@code while (c) {..}}, or {@code do {..} while (c);} when {@code doWhile}. */
    record While(Expr condition, Block body, boolean doWhile, Pos pos) implements Stmt {
        @Override
        public <R> R accept(Visitor<R> visitor) {
            return visitor.visitWhile(this);
        }
    }

    /**
     * {@code for (!i = init; !i cmp bound; update)}: {@code comparison} is one of
     * {@code lt le gt ge == !=}; {@code update} is {@code ++ -- += -= *= /=} (with {@code step})
     * or {@code =} with a call in {@code step}.
     */
    record For(String variable, Expr init, String comparison, Expr bound, String update, Expr step,
               Block body, Pos pos) implements Stmt {
        @Override
        public <R> R accept(Visitor<R> visitor) {
            return visitor.visitFor(this);
        }
    }

    /** {@code foreach (!x : collection) {..}}. */
    record Foreach(String variable, Expr collection, Block body, Pos pos) implements Stmt {
        @Override
        public <R> R accept(Visitor<R> visitor) {
            return visitor.visitForeach(this);
        }
    }

    /** {@code try {..} catch (..) {..} finally {..}}; {@code finallyBlock} is null without finally. */
    record Try(Block body, List<Catch> catches, Block finallyBlock, Pos pos) implements Stmt {
        public Try {
            catches = List.copyOf(catches);
        }

        @Override
        public <R> R accept(Visitor<R> visitor) {
            return visitor.visitTry(this);
        }
    }

    /** {@code catch(STATUS, !e)}: {@code status} null takes any failure; {@code variable} may be null. */
    record Catch(String status, String variable, Block body, Pos pos) {
    }

    /** {@code exit(status, condition)}; both may be null (status FAIL). */
    record Exit(Expr status, Expr condition, Pos pos) implements Stmt {
        @Override
        public <R> R accept(Visitor<R> visitor) {
            return visitor.visitExit(this);
        }
    }

    /** {@code return;}. */
    record Return(Pos pos) implements Stmt {
        @Override
        public <R> R accept(Visitor<R> visitor) {
            return visitor.visitReturn(this);
        }
    }
}
