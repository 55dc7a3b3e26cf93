package io.goalmanager.asl;

import org.antlr.v4.runtime.BaseErrorListener;
import org.antlr.v4.runtime.InputMismatchException;
import org.antlr.v4.runtime.NoViableAltException;
import org.antlr.v4.runtime.Parser;
import org.antlr.v4.runtime.ParserRuleContext;
import org.antlr.v4.runtime.RecognitionException;
import org.antlr.v4.runtime.Recognizer;
import org.antlr.v4.runtime.Token;
import org.antlr.v4.runtime.Vocabulary;
import org.antlr.v4.runtime.misc.IntervalSet;
import org.antlr.v4.runtime.tree.TerminalNode;

import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;

/**
 * Collects ANTLR's syntax errors and words them plainly: {@code unexpected '{', expected ')' or a
 * role such as "Symbol ?x"}, {@code unterminated string}, {@code unexpected character '#'}.
 */
final class SyntaxErrors extends BaseErrorListener {
    /** Stop collecting after this many errors in one file: the rest are usually echoes. */
    static final int MAX_ERRORS = 50;

    private final String source;
    private final List<AslProblem> problems = new ArrayList<>();
    private int lastLine = -1;
    private int lastColumn = -1;

    SyntaxErrors(String source) {
        this.source = source;
    }

    List<AslProblem> problems() {
        return problems;
    }

    @Override
    public void syntaxError(Recognizer<?, ?> recognizer, Object offendingSymbol, int line, int charPositionInLine,
                            String msg, RecognitionException e) {
        if (problems.size() >= MAX_ERRORS) {
            return;
        }
        int column = charPositionInLine + 1;
        Token previous = null;
        if (msg.startsWith("missing ") && recognizer instanceof Parser) {
            // a missing ';' or ')' belongs right after the token before it, not on the next line
            previous = ((Parser) recognizer).getInputStream().LT(-1);
            if (previous != null && previous.getType() != Token.EOF && previous.getText() != null) {
                String t = previous.getText();
                int nl = t.lastIndexOf('\n');
                line = previous.getLine() + (int) t.chars().filter(ch -> ch == '\n').count();
                column = nl < 0 ? previous.getCharPositionInLine() + t.length() + 1 : t.length() - nl;
            } else {
                previous = null;
            }
        }
        if (e instanceof NoViableAltException && ((NoViableAltException) e).getStartToken() != null) {
            Token start = ((NoViableAltException) e).getStartToken();
            if (orphan(start.getType()) != null || startsAction(start, recognizer)) {
                line = start.getLine(); // the word that cannot start here is the error, not what follows it
                column = start.getCharPositionInLine() + 1;
            }
        }
        if (line == lastLine && column == lastColumn) {
            return; // one message per position
        }
        lastLine = line;
        lastColumn = column;
        String text;
        if (offendingSymbol instanceof Token && recognizer instanceof Parser) {
            text = describe((Parser) recognizer, (Token) offendingSymbol, previous, msg, e);
        } else {
            text = msg;
        }
        if (isMissingSemicolonBeforeBrace(offendingSymbol, msg, e)) {
            // DIARC's parser puts the ';' in and loads the file (try { exit(FAIL) } finally ...);
            // the tree is whole, so this one is a warning: every other syntax error loads nothing
            problems.add(new AslProblem(source, line, column, AslProblem.Severity.WARNING,
                    text + " (before '}'; taken as if it were there, as DIARC does)"));
            return;
        }
        problems.add(new AslProblem(source, line, column, AslProblem.Severity.ERROR, text));
    }

    /** ANTLR's single-token insertion of a ';' right before a '}': the only repair that is kept. */
    private static boolean isMissingSemicolonBeforeBrace(Object offendingSymbol, String msg, RecognitionException e) {
        return e == null && offendingSymbol instanceof Token && ((Token) offendingSymbol).getType() == ASLLexer.RBRACE
                && msg.startsWith("missing ';'");
    }

    /** True when a syntax error (not only a repaired ';') was found. */
    boolean hasErrors() {
        for (AslProblem p : problems) {
            if (p.isError()) {
                return true;
            }
        }
        return false;
    }

    private static String describe(Parser parser, Token token, Token previous, String msg, RecognitionException e) {
        int type = token.getType();
        if (type == ASLLexer.BAD_STRING) {
            return "unterminated string (no closing \")";
        }
        if (type == ASLLexer.BAD_COMMENT) {
            return "unterminated comment (no closing */)";
        }
        if (type == ASLLexer.UNEXPECTED) {
            return "unexpected character '" + token.getText() + "'";
        }
        if (type == Token.EOF) {
            Token open = unclosedBrace(parser.getContext());
            if (open != null) {
                return "unexpected end of file: the { at " + open.getLine() + ":" + (open.getCharPositionInLine() + 1)
                        + " is never closed";
            }
        }
        String found = show(token);
        if (msg.startsWith("missing ")) {
            // "missing ';' at '}'"
            int at = msg.lastIndexOf(" at ");
            String what = at > 0 ? msg.substring("missing ".length(), at) : msg.substring("missing ".length());
            return previous != null ? "missing " + friendly(what) + " after " + show(previous)
                    : "missing " + friendly(what) + " before " + found;
        }
        ParserRuleContext ctx = parser.getContext();
        if (e instanceof NoViableAltException) {
            Token start = ((NoViableAltException) e).getStartToken();
            String orphan = start == null ? null : orphan(start.getType());
            if (orphan != null && isStatementLevel(ctx)) {
                return orphan;
            }
            if (start != null && startsAction(start, parser)) {
                Token open = unclosedBrace(ctx);
                return "a new action starts here, but the { at " + open.getLine() + ":"
                        + (open.getCharPositionInLine() + 1) + " is never closed";
            }
            if (start != null && start.getTokenIndex() != token.getTokenIndex() && token.getTokenIndex() > 0) {
                // the alternatives were told apart only at this token: what could start the construct
                // says nothing useful here, the token before it does
                Token before = parser.getInputStream().get(token.getTokenIndex() - 1);
                String hint = hintFor(ctx);
                return "unexpected " + found + " after " + show(before) + (hint == null ? "" : ", expected " + hint);
            }
        }
        IntervalSet expected = null;
        if (e instanceof InputMismatchException || e instanceof NoViableAltException) {
            expected = e.getExpectedTokens();
        } else if (msg.startsWith("extraneous input")) {
            expected = parser.getExpectedTokens();
        }
        String want = expected == null ? null : expectation(expected, parser.getVocabulary());
        if (want != null && (ctx instanceof ASLParser.RoleContext || ctx instanceof ASLParser.RoleNameContext)) {
            want = "the role's name such as ?x after its type";
        } else if (want != null && want.contains("a name")
                && (ctx instanceof ASLParser.ActionDefContext || ctx instanceof ASLParser.RoleListContext)) {
            want = want.replace("a name", "a role such as Symbol ?x");
        } else if (ctx instanceof ASLParser.ScriptContext && token.getType() == ASLLexer.RBRACE) {
            return "unexpected '}' outside any action (one '}' too many, or an earlier error ended the action)";
        } else if (ctx instanceof ASLParser.ScriptContext && token.getTokenIndex() > 0
                && parser.getInputStream().get(token.getTokenIndex() - 1).getType() == ASLLexer.RBRACE) {
            Token end = parser.getInputStream().get(token.getTokenIndex() - 1);
            return "unexpected " + found + " outside any action (the action before it ended with the } at "
                    + end.getLine() + ":" + (end.getCharPositionInLine() + 1) + "; is there one } too many?)";
        } else if (want != null && ctx instanceof ASLParser.ScriptContext && want.contains("'('")) {
            want += " (an action starts with its return roles: () = name(...) { ... })";
        } else if (want != null && want.contains("a name")) {
            if (ctx instanceof ASLParser.EffectsBlockContext) {
                want = want.replace("a name", "an effect such as success : done(?x);");
            } else if (ctx instanceof ASLParser.ConditionsBlockContext || ctx instanceof ASLParser.OrBlockContext) {
                want = want.replace("a name", "a condition such as pre : ready(?actor);");
            }
        }
        return "unexpected " + found + (want == null ? "" : ", expected " + want);
    }

    /** The message for a statement that starts with a word that only continues another one. */
    private static String orphan(int tokenType) {
        switch (tokenType) {
            case ASLLexer.CATCH:
                return "catch must follow a try block";
            case ASLLexer.FINALLY:
                return "finally must follow a try block or its catch blocks";
            case ASLLexer.ELSE:
            case ASLLexer.ELSEIF:
                return "else and elseif must follow an if block";
            default:
                return null;
        }
    }

    /**
     * True for a '(' at the start of a line inside an action body: by convention the header of
     * the next action, which means a '}' is missing above it.
     */
    private static boolean startsAction(Token start, Recognizer<?, ?> recognizer) {
        if (start.getType() != ASLLexer.LPAREN || start.getCharPositionInLine() != 0 || !(recognizer instanceof Parser)) {
            return false;
        }
        ParserRuleContext ctx = ((Parser) recognizer).getContext();
        return isStatementLevel(ctx) && unclosedBrace(ctx) != null;
    }

    private static boolean isStatementLevel(ParserRuleContext ctx) {
        return ctx instanceof ASLParser.StatementContext || ctx instanceof ASLParser.ItemContext
                || ctx instanceof ASLParser.BodyContext || ctx instanceof ASLParser.BlockContext
                || ctx instanceof ASLParser.DeclarationContext || ctx instanceof ASLParser.JavaTypeContext
                || ctx instanceof ASLParser.QualifiedNameContext;
    }

    /** What a construct looks like, for the rules whose mistakes are common. */
    private static String hintFor(ParserRuleContext ctx) {
        if (ctx instanceof ASLParser.ForUpdateContext) {
            return "a for update such as !i++, !i += 2 or !i = op:+(!i, 2)";
        }
        if (ctx instanceof ASLParser.ForCondContext) {
            return "a for condition such as !i lt 10";
        }
        if (ctx instanceof ASLParser.CatchClauseContext) {
            return "catch(STATUS, !e), catch(!e) or catch()";
        }
        if (ctx instanceof ASLParser.CallContext) {
            return "a call such as act:name(...)";
        }
        return null;
    }

    /** The '{' of the innermost rule being parsed that has one but no '}' yet (at end of file). */
    private static Token unclosedBrace(ParserRuleContext ctx) {
        for (ParserRuleContext c = ctx; c != null; c = c.getParent()) {
            TerminalNode open = c.getToken(ASLLexer.LBRACE, 0);
            if (open != null && c.getToken(ASLLexer.RBRACE, 0) == null) {
                return open.getSymbol();
            }
        }
        return null;
    }

    private static String show(Token t) {
        if (t.getType() == Token.EOF) {
            return "end of file";
        }
        String s = t.getText();
        if (s.length() > 30) {
            s = s.substring(0, 27) + "...";
        }
        return "'" + s.replace("\n", "\\n") + "'";
    }

    /** A short list of what could come next, or null when the list would not help. */
    private static String expectation(IntervalSet set, Vocabulary vocabulary) {
        Set<String> names = new LinkedHashSet<>();
        boolean name = set.contains(ASLLexer.NAME);
        for (int t : set.toArray()) {
            if (name && isKeyword(vocabulary, t)) {
                continue; // keywords are names too; "a name" says it
            }
            if (t == Token.EOF) {
                names.add("end of file");
                continue;
            }
            names.add(friendly(vocabulary.getDisplayName(t)));
        }
        if (names.isEmpty() || names.size() > 6) {
            return null;
        }
        List<String> list = new ArrayList<>(names);
        if (list.size() == 1) {
            return list.get(0);
        }
        return String.join(", ", list.subList(0, list.size() - 1)) + " or " + list.get(list.size() - 1);
    }

    private static boolean isKeyword(Vocabulary vocabulary, int type) {
        String literal = vocabulary.getLiteralName(type);
        return literal != null && literal.length() > 2 && Character.isLetter(literal.charAt(1));
    }

    private static String friendly(String displayName) {
        switch (displayName) {
            case "NAME":
                return "a name";
            case "GVAR":
                return "a ?variable";
            case "LVAR":
                return "a !variable";
            case "NUMBER":
                return "a number";
            case "STRING":
                return "a string";
            default:
                return displayName;
        }
    }
}
