package io.goalmanager.editor;

import org.fife.ui.rsyntaxtextarea.Token;
import org.junit.jupiter.api.Test;

import javax.swing.text.Segment;
import java.util.ArrayList;
import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;

class AslTokenMakerTest {
    /** One token as "lexeme=type" for the paintable tokens of a line. */
    private static List<String> tokens(String line, int initial) {
        AslTokenMaker tm = new AslTokenMaker();
        char[] a = line.toCharArray();
        Token t = tm.getTokenList(new Segment(a, 0, a.length), initial, 100);
        List<String> out = new ArrayList<>();
        for (; t != null && t.isPaintable(); t = t.getNextToken()) {
            if (t.getType() != Token.WHITESPACE) {
                out.add(t.getLexeme() + "=" + t.getType());
            }
        }
        return out;
    }

    private static List<String> tokens(String line) {
        return tokens(line, Token.NULL);
    }

    private static int lastType(String line, int initial) {
        AslTokenMaker tm = new AslTokenMaker();
        char[] a = line.toCharArray();
        return tm.getLastTokenTypeOnLine(new Segment(a, 0, a.length), initial);
    }

    @Test
    void keywordsVariablesAndCalls() {
        assertThat(tokens("if (act:walk(?to)) { !n = op:+(!n, 1); }")).containsExactly(
                "if=" + Token.RESERVED_WORD, "(=" + Token.SEPARATOR, "act:=" + Token.PREPROCESSOR,
                "walk=" + Token.FUNCTION, "(=" + Token.SEPARATOR, "?to=" + Token.VARIABLE, ")=" + Token.SEPARATOR,
                ")=" + Token.SEPARATOR, "{=" + Token.SEPARATOR, "!n=" + Token.ANNOTATION, "==" + Token.OPERATOR,
                "op:=" + Token.PREPROCESSOR, "+=" + Token.FUNCTION, "(=" + Token.SEPARATOR, "!n=" + Token.ANNOTATION,
                ",=" + Token.SEPARATOR, "1=" + Token.LITERAL_NUMBER_DECIMAL_INT, ")=" + Token.SEPARATOR,
                ";=" + Token.SEPARATOR, "}=" + Token.SEPARATOR);
    }

    @Test
    void aVariableAsTheNameCalled() {
        assertThat(tokens("goal:!state; op:!=(?a, 1);")).containsExactly("goal:=" + Token.PREPROCESSOR,
                "!state=" + Token.ANNOTATION, ";=" + Token.SEPARATOR, "op:=" + Token.PREPROCESSOR,
                "!==" + Token.FUNCTION, "(=" + Token.SEPARATOR, "?a=" + Token.VARIABLE, ",=" + Token.SEPARATOR,
                "1=" + Token.LITERAL_NUMBER_DECIMAL_INT, ")=" + Token.SEPARATOR, ";=" + Token.SEPARATOR);
    }

    @Test
    void sectionKeywordsAndObserveFlagsAreNotCalls() {
        assertThat(tokens("pre obs : at(?actor, kitchen);")).startsWith("pre=" + Token.RESERVED_WORD_2,
                "obs=" + Token.RESERVED_WORD_2, ":=" + Token.OPERATOR, "at=" + Token.IDENTIFIER);
        assertThat(tokens("?a.obs:seen(x);")).startsWith("?a=" + Token.VARIABLE, ".=" + Token.SEPARATOR,
                "obs:=" + Token.PREPROCESSOR, "seen=" + Token.FUNCTION);
        // a section word used as a predicate name is a name
        assertThat(tokens("success : cancel(x);")).startsWith("success=" + Token.RESERVED_WORD_2,
                ":=" + Token.OPERATOR, "cancel=" + Token.IDENTIFIER);
    }

    @Test
    void definitionNameTypesAndConstants() {
        assertThat(tokens("(java.lang.String ?r) = fetch[\"get it\"](Symbol ?obj:physobj) {")).containsExactly(
                "(=" + Token.SEPARATOR, "java.lang.String=" + Token.DATA_TYPE, "?r=" + Token.VARIABLE,
                ")=" + Token.SEPARATOR, "==" + Token.OPERATOR, "fetch=" + Token.FUNCTION, "[=" + Token.SEPARATOR,
                "\"get it\"=" + Token.LITERAL_STRING_DOUBLE_QUOTE, "]=" + Token.SEPARATOR, "(=" + Token.SEPARATOR,
                "Symbol=" + Token.DATA_TYPE, "?obj=" + Token.VARIABLE, ":=" + Token.OPERATOR,
                "physobj=" + Token.DATA_TYPE, ")=" + Token.SEPARATOR, "{=" + Token.SEPARATOR);
        assertThat(tokens("catch (FAIL_PRECONDITIONS, !e) {")).contains("FAIL_PRECONDITIONS=" + Token.LITERAL_CHAR,
                "catch=" + Token.RESERVED_WORD);
        assertThat(tokens("robot1.act:walk();")).startsWith("robot1=" + Token.IDENTIFIER, ".=" + Token.SEPARATOR,
                "act:=" + Token.PREPROCESSOR);
    }

    @Test
    void numbersWithSuffixes() {
        assertThat(tokens("f(1l, 0.5f, 2.0d, 3, 1e3, .5)")).contains("1l=" + Token.LITERAL_NUMBER_DECIMAL_INT,
                "0.5f=" + Token.LITERAL_NUMBER_FLOAT, "2.0d=" + Token.LITERAL_NUMBER_FLOAT,
                "3=" + Token.LITERAL_NUMBER_DECIMAL_INT, "1e3=" + Token.LITERAL_NUMBER_FLOAT,
                ".5=" + Token.LITERAL_NUMBER_FLOAT);
    }

    @Test
    void stringsWithEscapesAndInterpolation() {
        // \" does not end the string; ?who is interpolated, \?x stays text
        assertThat(tokens("op:log(\"info\", \"say \\\"hi\\\" to ?who, not \\?x\");")).containsSubsequence(
                "\"say \\\"hi\\\" to =" + Token.LITERAL_STRING_DOUBLE_QUOTE, "?who=" + Token.VARIABLE,
                ", not \\?x\"=" + Token.LITERAL_STRING_DOUBLE_QUOTE, ")=" + Token.SEPARATOR);
    }

    @Test
    void commentsAndStringsCarryOverLines() {
        assertThat(tokens("x(); // a comment")).endsWith("// a comment=" + Token.COMMENT_EOL);
        assertThat(lastType("x(); /* starts here", Token.NULL)).isEqualTo(Token.COMMENT_MULTILINE);
        assertThat(lastType("still inside", Token.COMMENT_MULTILINE)).isEqualTo(Token.COMMENT_MULTILINE);
        assertThat(lastType("", Token.COMMENT_MULTILINE)).isEqualTo(Token.COMMENT_MULTILINE);
        assertThat(tokens("ends */ act:go();", Token.COMMENT_MULTILINE)).startsWith(
                "ends */=" + Token.COMMENT_MULTILINE, "act:=" + Token.PREPROCESSOR);
        assertThat(lastType("ends */ act:go();", Token.COMMENT_MULTILINE)).isEqualTo(Token.NULL);
        assertThat(lastType("/* closed */", Token.NULL)).isEqualTo(Token.NULL);
        // a string over two lines, as the grammar allows
        assertThat(lastType("op:log(\"info\", \"first line", Token.NULL)).isEqualTo(Token.LITERAL_STRING_DOUBLE_QUOTE);
        assertThat(lastType("ends with ?x", Token.LITERAL_STRING_DOUBLE_QUOTE)).isEqualTo(Token.LITERAL_STRING_DOUBLE_QUOTE);
        assertThat(tokens("second\");", Token.LITERAL_STRING_DOUBLE_QUOTE)).containsExactly(
                "second\"=" + Token.LITERAL_STRING_DOUBLE_QUOTE, ")=" + Token.SEPARATOR, ";=" + Token.SEPARATOR);
    }

    @Test
    void tokenOffsetsAreDocumentOffsets() {
        AslTokenMaker tm = new AslTokenMaker();
        char[] a = "xx act:go();".toCharArray();
        // the segment starts at index 3 of its array ("act:go();"), which is document offset 40
        Token t = tm.getTokenList(new Segment(a, 3, a.length - 3), Token.NULL, 40);
        assertThat(t.getLexeme()).isEqualTo("act:");
        assertThat(t.getOffset()).isEqualTo(40);
        assertThat(t.getNextToken().getOffset()).isEqualTo(44);
    }

    @Test
    void lineCommentsAndBraces() {
        AslTokenMaker tm = new AslTokenMaker();
        assertThat(tm.getLineCommentStartAndEnd(0)).containsExactly("//", null);
        assertThat(tm.getCurlyBracesDenoteCodeBlocks(0)).isTrue();
    }
}
