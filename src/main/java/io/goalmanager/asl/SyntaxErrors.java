package io.goalmanager.asl;

import org.antlr.v4.runtime.BaseErrorListener;
import org.antlr.v4.runtime.InputMismatchException;
import org.antlr.v4.runtime.NoViableAltException;
import org.antlr.v4.runtime.Parser;
import org.antlr.v4.runtime.RecognitionException;
import org.antlr.v4.runtime.Recognizer;
import org.antlr.v4.runtime.Token;
import org.antlr.v4.runtime.Vocabulary;
import org.antlr.v4.runtime.misc.IntervalSet;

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
        problems.add(new AslProblem(source, line, column, AslProblem.Severity.ERROR, text));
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
        String found = show(token);
        if (msg.startsWith("missing ")) {
            // "missing ';' at '}'"
            int at = msg.lastIndexOf(" at ");
            String what = at > 0 ? msg.substring("missing ".length(), at) : msg.substring("missing ".length());
            return previous != null ? "missing " + friendly(what) + " after " + show(previous)
                    : "missing " + friendly(what) + " before " + found;
        }
        IntervalSet expected = null;
        if (e instanceof InputMismatchException || e instanceof NoViableAltException) {
            expected = e.getExpectedTokens();
        } else if (msg.startsWith("extraneous input")) {
            expected = parser.getExpectedTokens();
        }
        String want = expected == null ? null : expectation(expected, parser.getVocabulary());
        return "unexpected " + found + (want == null ? "" : ", expected " + want);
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
