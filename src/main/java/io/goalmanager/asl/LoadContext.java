package io.goalmanager.asl;

import io.goalmanager.asl.ASLParser.VariableContext;
import io.goalmanager.asl.ast.Pos;
import org.antlr.v4.runtime.ParserRuleContext;
import org.antlr.v4.runtime.Token;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;

/**
 * What the builders of one script file share: its name, the problems found so far, and, for the
 * action being built, the variables it defines and the reads to check against them.
 */
final class LoadContext {
    /** A variable read at a position: a warning there when nothing defines the variable. */
    private record VariableRead(String name, Token at) {
    }

    final String source;
    final List<AslProblem> problems = new ArrayList<>();
    // per action: names that are defined somewhere, and reads to check against them
    private Set<String> defined = new HashSet<>();
    private List<VariableRead> reads = new ArrayList<>();

    LoadContext(String source) {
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

    // ------------------------------------------------------------------ variables of the current action

    /** Starts an action: only {@code ?actor} is defined. */
    void startAction() {
        defined = new HashSet<>();
        reads = new ArrayList<>();
        defined.add("?actor");
    }

    /** {@code name} is defined (a role, declared, assigned, a loop or catch variable, bound by a condition). */
    void define(String name) {
        defined.add(name);
    }

    /** {@code name} is read at {@code at}. */
    void read(String name, Token at) {
        reads.add(new VariableRead(name, at));
    }

    /**
     * Ends an action: a variable read but never defined is a warning at its first read. DIARC
     * creates a variable where it is first used; here too, with a warning (an error with -check
     * -strict): it is most often a misspelt name.
     */
    void endAction() {
        for (VariableRead read : reads) {
            if (defined.add(read.name())) {
                warning(read.at(), "unknown variable " + read.name() + " (not a role, and never declared,"
                        + " assigned or bound by a condition): it starts unbound, as in DIARC");
            }
        }
    }

    /** A variable as written, {@code ?obj:physobj}: its name and its semantic type (null when none). */
    record TypedName(String name, String semanticType) {
        static TypedName of(String text) {
            int colon = text.indexOf(':');
            return colon < 0 ? new TypedName(text, null)
                    : new TypedName(text.substring(0, colon), text.substring(colon + 1));
        }
    }

    /** A variable's name without its semantic type. */
    static String varName(VariableContext v) {
        return TypedName.of(v.getText()).name();
    }
}
