package io.goalmanager.asl;

import io.goalmanager.asl.ast.Block;
import io.goalmanager.asl.ast.Expr;
import io.goalmanager.asl.ast.Stmt;

import java.util.List;

import static io.goalmanager.asl.ExpressionWriter.call;
import static io.goalmanager.asl.ExpressionWriter.condition;
import static io.goalmanager.asl.ExpressionWriter.rightHandSide;
import static io.goalmanager.asl.ExpressionWriter.value;
import static io.goalmanager.asl.LiteralWriter.ident;
import static io.goalmanager.asl.LiteralWriter.variable;

/** Statements as ASL text, one or more indented lines each. */
final class StatementWriter implements Stmt.Visitor<Void> {
    private static final String INDENT = "    ";

    private final StringBuilder out;
    private final TypeNames types;
    private int depth;

    StatementWriter(StringBuilder out, TypeNames types) {
        this.out = out;
        this.types = types;
    }

    /** Writes {@code s} indented by {@code depth} levels. */
    void write(Stmt s, int depth) {
        int outer = this.depth;
        this.depth = depth;
        try {
            s.accept(this);
        } finally {
            this.depth = outer;
        }
    }

    /** {@code { ... }} at the current depth, its statements one level deeper. */
    private void block(Block b) {
        if (b.isEmpty()) {
            out.append("{ }");
            return;
        }
        out.append("{\n");
        for (Stmt s : b.statements()) {
            write(s, depth + 1);
        }
        line().append('}');
    }

    private StringBuilder line() {
        return indent(out, depth);
    }

    static StringBuilder indent(StringBuilder out, int depth) {
        for (int i = 0; i < depth; i++) {
            out.append(INDENT);
        }
        return out;
    }

    @Override
    public Void visitEval(Stmt.Eval s) {
        Expr e = s.expr();
        line();
        if (e instanceof Expr.Async) {
            out.append("async ");
            block(((Expr.Async) e).body());
            out.append('\n');
        } else {
            out.append(ExpressionWriter.statement(e)).append(";\n");
        }
        return null;
    }

    @Override
    public Void visitAssign(Stmt.Assign a) {
        List<String> targets = a.targets();
        if (targets.isEmpty()) {
            throw new IllegalArgumentException("an assignment needs a target");
        }
        Expr v = a.value();
        boolean call = v instanceof Expr.Call;
        if (targets.size() > 1 && !call) {
            throw new IllegalArgumentException("only a call gives several values: " + a);
        }
        line();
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
            block(((Expr.Async) v).body());
            out.append('\n');
        } else {
            out.append(rightHandSide(v)).append(";\n");
        }
        return null;
    }

    @Override
    public Void visitDeclare(Stmt.Declare d) {
        line().append(types.of(d.type())).append(' ').append(variable(d.name(), "variable"));
        if (d.init() instanceof Expr.Async) {
            out.append(" = async ");
            block(((Expr.Async) d.init()).body());
        } else if (d.init() != null) {
            out.append(" = ").append(rightHandSide(d.init()));
        }
        out.append(";\n");
        return null;
    }

    @Override
    public Void visitIf(Stmt.If f) {
        line();
        for (int i = 0; i < f.branches().size(); i++) {
            Stmt.Branch br = f.branches().get(i);
            out.append(i == 0 ? "if (" : " elseif (").append(condition(br.condition())).append(") ");
            block(br.body());
        }
        if (!f.otherwise().isEmpty()) {
            out.append(" else ");
            block(f.otherwise());
        }
        out.append('\n');
        return null;
    }

    @Override
    public Void visitWhile(Stmt.While w) {
        line();
        if (w.doWhile()) {
            out.append("do ");
            block(w.body());
            out.append(" while (").append(condition(w.condition())).append(");\n");
        } else {
            out.append("while (").append(condition(w.condition())).append(") ");
            block(w.body());
            out.append('\n');
        }
        return null;
    }

    @Override
    public Void visitFor(Stmt.For f) {
        String v = variable(f.variable(), "loop variable");
        line().append("for (").append(v);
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
        block(f.body());
        out.append('\n');
        return null;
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

    @Override
    public Void visitForeach(Stmt.Foreach f) {
        // the space before ':' matters: "!x:list" would read as a typed variable
        line().append("foreach (").append(variable(f.variable(), "loop variable")).append(" : ")
                .append(value(f.collection())).append(") ");
        block(f.body());
        out.append('\n');
        return null;
    }

    @Override
    public Void visitTry(Stmt.Try t) {
        line().append("try ");
        block(t.body());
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
            block(c.body());
        }
        if (t.finallyBlock() != null) {
            out.append(" finally ");
            block(t.finallyBlock());
        }
        out.append('\n');
        return null;
    }

    @Override
    public Void visitExit(Stmt.Exit x) {
        line().append("exit(");
        if (x.status() != null) {
            out.append(value(x.status()));
            if (x.condition() != null) {
                out.append(", ").append(value(x.condition()));
            }
        } else if (x.condition() != null) {
            throw new IllegalArgumentException("exit with a condition needs a status");
        }
        out.append(");\n");
        return null;
    }

    @Override
    public Void visitReturn(Stmt.Return r) {
        line().append("return;\n");
        return null;
    }
}
