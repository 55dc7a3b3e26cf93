package io.goalmanager.asl;

import org.antlr.v4.runtime.CommonToken;
import org.junit.jupiter.api.Test;

import java.util.concurrent.ConcurrentHashMap;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

/**
 * The loader's builders dispatch over the grammar's labelled alternatives with ANTLR's visitor.
 * An alternative a builder has no visit for must fail at once with its name, never be built as
 * something else: these parse tree nodes stand for an alternative added to the grammar but not to
 * the builders.
 */
class BuilderDispatchTest {
    private final LoadContext ctx = new LoadContext("probe.asl");
    private final ExpressionBuilder exprs = new ExpressionBuilder(ctx, null);
    private final StatementBuilder statements = new StatementBuilder(ctx,
            new TypeBuilder(ctx, getClass().getClassLoader(), new ConcurrentHashMap<>()), exprs);

    /** A statement alternative the builders do not know. */
    static final class ProbeStmtContext extends ASLParser.StatementContext {
    }

    /** A value alternative the builders do not know. */
    static final class ProbeValueContext extends ASLParser.ValueContext {
    }

    @Test
    void aStatementAlternativeWithoutABuilderIsAnIllegalStateNamingIt() {
        assertThatThrownBy(() -> statements.statement(new ProbeStmtContext()))
                .isInstanceOf(IllegalStateException.class)
                .hasMessageContaining("no statement builder for ProbeStmtContext");
    }

    @Test
    void aValueAlternativeWithoutABuilderIsAnIllegalStateNamingIt() {
        assertThatThrownBy(() -> exprs.value(new ProbeValueContext()))
                .isInstanceOf(IllegalStateException.class)
                .hasMessageContaining("no expression builder for ProbeValueContext");
    }

    @Test
    void aStatementTheParserLeftWithoutAnAlternativeIsReportedWhereItIs() {
        ASLParser.StatementContext unfinished = new ASLParser.StatementContext();
        CommonToken at = new CommonToken(ASLLexer.NAME, "x");
        at.setLine(3);
        at.setCharPositionInLine(4);
        unfinished.start = at;
        assertThat(statements.statement(unfinished)).isNull();
        assertThat(ctx.problems)
                .containsExactly(new AslProblem("probe.asl", 3, 5, AslProblem.Severity.ERROR, "statement not understood"));
    }
}
