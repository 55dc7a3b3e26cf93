package io.goalmanager.editor;

import org.fife.ui.rsyntaxtextarea.Token;
import org.fife.ui.rsyntaxtextarea.TokenMakerBase;

import javax.swing.text.Segment;
import java.util.Set;

/**
 * Splits ASL text into highlighted tokens for RSyntaxTextArea, following the lexer rules of
 * {@code ASL.g4}: control keywords, section keywords ({@code conditions}, {@code pre},
 * {@code success}, ...), call kinds ({@code act:}, {@code op:}, {@code tsc:}, {@code goal:},
 * {@code obs:}, {@code state:}) and the name called, {@code ?roles} and {@code !locals} (with a
 * {@code :type}), strings with escapes and the variables they interpolate, numbers with a type
 * suffix, {@code //} and {@code /* *}{@code /} comments, status constants and type names.
 *
 * <p>Block comments and strings may span lines (the grammar allows both): a line that ends inside
 * one ends with a token of that type, which is how RSyntaxTextArea carries the state to the next
 * line. Token type slots used beyond their usual meaning: {@link Token#ANNOTATION} holds
 * {@code !locals}, {@link Token#PREPROCESSOR} a call kind with its colon, {@link Token#LITERAL_CHAR}
 * an upper-case constant such as {@code FAIL_PRECONDITIONS}.
 */
public final class AslTokenMaker extends TokenMakerBase {
    /** The syntax style key the editor registers this token maker under. */
    public static final String SYNTAX_STYLE = "text/asl";

    private static final Set<String> CONTROL = Set.of("if", "elseif", "else", "while", "do", "for", "foreach",
            "try", "catch", "finally", "exit", "return", "async", "join", "import", "as");
    private static final Set<String> SECTIONS = Set.of("conditions", "effects", "pre", "overall", "obligation",
            "always", "success", "failure", "nonperf", "locks", "observes", "onInterrupt", "recovery", "cancel",
            "suspend", "resume", "reset", "or", "obs", "infer");
    private static final Set<String> CALL_KINDS = Set.of("act", "op", "tsc", "goal", "obs", "state");
    private static final Set<String> TWO_CHAR_OPERATORS =
            Set.of("++", "--", "+=", "-=", "*=", "/=", "==", "!=", "||", "&&", "<=", ">=");
    private static final Set<String> TYPES = Set.of("int", "long", "double", "float", "boolean", "short", "byte",
            "char", "void");

    // position bookkeeping of the line being scanned
    private char[] buf;
    private int delta;
    // the last significant (non-blank, non-comment) text of the line, for context rules
    private String lastSignificant;
    private boolean lineStartsWithParen;

    /** Creates a token maker (RSyntaxTextArea makes one per document). */
    public AslTokenMaker() {
    }

    @Override
    public Token getTokenList(Segment text, int initialTokenType, int startOffset) {
        resetTokenList();
        buf = text.array;
        int start = text.offset;
        int end = text.offset + text.count;
        delta = startOffset - text.offset;
        lastSignificant = null;
        lineStartsWithParen = false;
        int i = start;
        if (initialTokenType == Token.COMMENT_MULTILINE) {
            int close = indexOf(buf, i, end, '*', '/');
            if (close < 0) {
                add(i, end, Token.COMMENT_MULTILINE);
                return firstToken;
            }
            add(i, close + 2, Token.COMMENT_MULTILINE);
            i = close + 2;
        } else if (initialTokenType == Token.LITERAL_STRING_DOUBLE_QUOTE) {
            i = string(i, end, false);
            if (i < 0) {
                return firstToken;
            }
        }
        int first = nextSignificantIndex(i, end);
        lineStartsWithParen = first < end && buf[first] == '(';
        while (i < end) {
            char c = buf[i];
            if (Character.isWhitespace(c)) {
                int j = i;
                while (j < end && Character.isWhitespace(buf[j])) {
                    j++;
                }
                add(i, j, Token.WHITESPACE);
                i = j;
            } else if (c == '/' && i + 1 < end && buf[i + 1] == '/') {
                add(i, end, Token.COMMENT_EOL);
                i = end;
            } else if (c == '/' && i + 1 < end && buf[i + 1] == '*') {
                int close = indexOf(buf, i + 2, end, '*', '/');
                if (close < 0) {
                    add(i, end, Token.COMMENT_MULTILINE);
                    return firstToken; // the comment goes on on the next line
                }
                add(i, close + 2, Token.COMMENT_MULTILINE);
                i = close + 2;
            } else if (c == '"') {
                lastSignificant = "\"";
                i = string(i, end, true);
                if (i < 0) {
                    return firstToken; // the string goes on on the next line
                }
            } else if ((c == '?' || c == '!') && i + 1 < end && nameStart(buf[i + 1])) {
                i = variable(i, end);
            } else if (Character.isDigit(c) || (c == '.' && i + 1 < end && Character.isDigit(buf[i + 1]))) {
                i = number(i, end);
            } else if (nameStart(c)) {
                i = word(i, end);
            } else {
                i = operator(i, end);
            }
        }
        addNullToken();
        return firstToken;
    }

    /**
     * A string from {@code i} (its opening quote when {@code opening}, else the start of a line
     * inside a string) to its closing quote; interpolated {@code ?x}/{@code !x} get their own
     * tokens. Returns the index after the string, or -1 when the line ends inside it.
     */
    private int string(int i, int end, boolean opening) {
        int from = i;
        int j = opening ? i + 1 : i;
        while (j < end) {
            char c = buf[j];
            if (c == '\\' && j + 1 < end) {
                j += 2; // \" \\ \? \! and the rest: the next character is literal text
            } else if (c == '"') {
                add(from, j + 1, Token.LITERAL_STRING_DOUBLE_QUOTE);
                return j + 1;
            } else if ((c == '?' || c == '!') && j + 1 < end && nameStart(buf[j + 1])) {
                if (j > from) {
                    add(from, j, Token.LITERAL_STRING_DOUBLE_QUOTE);
                }
                int k = j + 1;
                while (k < end && namePart(buf[k])) {
                    k++;
                }
                add(j, k, c == '?' ? Token.VARIABLE : Token.ANNOTATION);
                from = k;
                j = k;
            } else {
                j++;
            }
        }
        // the line ends inside the string: the last token must be a string token to carry the state
        add(from, end, Token.LITERAL_STRING_DOUBLE_QUOTE);
        return -1;
    }

    private int variable(int i, int end) {
        int j = i + 1;
        while (j < end && namePart(buf[j])) {
            j++;
        }
        add(i, j, buf[i] == '?' ? Token.VARIABLE : Token.ANNOTATION);
        lastSignificant = "var";
        // a semantic type: ?obj:physobj
        if (j + 1 < end && buf[j] == ':' && nameStart(buf[j + 1])) {
            int k = j + 1;
            while (k < end && namePart(buf[k])) {
                k++;
            }
            add(j, j + 1, Token.OPERATOR);
            add(j + 1, k, Token.DATA_TYPE);
            return k;
        }
        return j;
    }

    private int number(int i, int end) {
        int j = i;
        boolean real = false;
        while (j < end && Character.isDigit(buf[j])) {
            j++;
        }
        if (j + 1 < end && buf[j] == '.' && Character.isDigit(buf[j + 1])) {
            real = true;
            j++;
            while (j < end && Character.isDigit(buf[j])) {
                j++;
            }
        }
        if (j < end && (buf[j] == 'e' || buf[j] == 'E')) {
            int k = j + 1;
            if (k < end && (buf[k] == '+' || buf[k] == '-')) {
                k++;
            }
            if (k < end && Character.isDigit(buf[k])) {
                real = true;
                j = k;
                while (j < end && Character.isDigit(buf[j])) {
                    j++;
                }
            }
        }
        if (j < end && "lLfFdD".indexOf(buf[j]) >= 0) {
            real |= "fFdD".indexOf(buf[j]) >= 0;
            j++;
        }
        add(i, j, real ? Token.LITERAL_NUMBER_FLOAT : Token.LITERAL_NUMBER_DECIMAL_INT);
        lastSignificant = "0";
        return j;
    }

    private int word(int i, int end) {
        int j = i;
        while (j < end && namePart(buf[j])) {
            j++;
        }
        String w = new String(buf, i, j - i);
        // a call kind: act:name, op:+, goal:p(..). "pre obs : p" (a flag) has a blank after the colon.
        if (CALL_KINDS.contains(w) && j + 1 < end && buf[j] == ':' && !Character.isWhitespace(buf[j + 1])
                && buf[j + 1] != ':') {
            add(i, j + 1, Token.PREPROCESSOR);
            int k = j + 1;
            if (nameStart(buf[k])) {
                while (k < end && namePart(buf[k])) {
                    k++;
                }
            } else if ((buf[k] == '?' || buf[k] == '!') && k + 1 < end && nameStart(buf[k + 1])) {
                lastSignificant = "call";
                return k; // a variable holding the predicate (goal:!state): scanned as a variable
            } else {
                while (k < end && "+-*/%=!<>|&".indexOf(buf[k]) >= 0) {
                    k++;
                }
            }
            if (k > j + 1) {
                add(j + 1, k, Token.FUNCTION);
            }
            lastSignificant = "call";
            return k;
        }
        // a dotted name (java.lang.String, robot1 before .act:)
        int k = j;
        int lastSegment = i;
        while (k + 1 < end && buf[k] == '.' && nameStart(buf[k + 1])) {
            int s = k + 1;
            int e = s;
            while (e < end && namePart(buf[e])) {
                e++;
            }
            String seg = new String(buf, s, e - s);
            if (CALL_KINDS.contains(seg) && e < end && buf[e] == ':') {
                break; // an actor prefix: robot1.act:walk
            }
            lastSegment = s;
            k = e;
        }
        if (k > j) {
            boolean type = Character.isUpperCase(buf[lastSegment]);
            add(i, k, type ? Token.DATA_TYPE : Token.IDENTIFIER);
            lastSignificant = "name";
            return k;
        }
        int next = nextSignificant(j, end);
        int type;
        if (CONTROL.contains(w)) {
            type = Token.RESERVED_WORD;
        } else if (w.equals("true") || w.equals("false")) {
            type = Token.LITERAL_BOOLEAN;
        } else if (SECTIONS.contains(w) && next != '(') {
            type = Token.RESERVED_WORD_2;
        } else if (TYPES.contains(w)) {
            type = Token.DATA_TYPE;
        } else if (isConstant(w)) {
            type = Token.LITERAL_CHAR;
        } else if (Character.isUpperCase(w.charAt(0))) {
            type = Token.DATA_TYPE;
        } else if ("=".equals(lastSignificant) && lineStartsWithParen && (next == '(' || next == '[')) {
            type = Token.FUNCTION; // the name of an action definition: () = name(...)
        } else {
            type = Token.IDENTIFIER;
        }
        add(i, j, type);
        lastSignificant = "name";
        return j;
    }

    private int operator(int i, int end) {
        char c = buf[i];
        int j = i + 1;
        if ("{}()[];,.".indexOf(c) >= 0) {
            add(i, j, Token.SEPARATOR);
        } else if ("+-*/%=!<>|&~:?".indexOf(c) >= 0) {
            if (j < end) {
                String two = new String(buf, i, 2);
                if (TWO_CHAR_OPERATORS.contains(two)) {
                    j++;
                }
            }
            add(i, j, Token.OPERATOR);
        } else {
            add(i, j, Token.ERROR_CHAR);
        }
        lastSignificant = new String(buf, i, j - i);
        return j;
    }

    private int nextSignificant(int j, int end) {
        j = nextSignificantIndex(j, end);
        return j < end ? buf[j] : -1;
    }

    private int nextSignificantIndex(int j, int end) {
        while (j < end && Character.isWhitespace(buf[j])) {
            j++;
        }
        return j;
    }

    /** SUCCESS, FAIL_PRECONDITIONS: an upper-case name of two or more characters. */
    private static boolean isConstant(String w) {
        if (w.length() < 2) {
            return false;
        }
        boolean letter = false;
        for (int i = 0; i < w.length(); i++) {
            char c = w.charAt(i);
            if (Character.isLowerCase(c)) {
                return false;
            }
            letter |= Character.isLetter(c);
        }
        return letter;
    }

    private void add(int from, int to, int type) {
        addToken(buf, from, to - 1, type, from + delta);
    }

    private static int indexOf(char[] a, int from, int end, char c1, char c2) {
        for (int i = from; i + 1 < end; i++) {
            if (a[i] == c1 && a[i + 1] == c2) {
                return i;
            }
        }
        return -1;
    }

    private static boolean nameStart(char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == '$';
    }

    private static boolean namePart(char c) {
        return nameStart(c) || (c >= '0' && c <= '9');
    }

    @Override
    public String[] getLineCommentStartAndEnd(int languageIndex) {
        return new String[] {"//", null};
    }

    @Override
    public boolean getCurlyBracesDenoteCodeBlocks(int languageIndex) {
        return true;
    }

    @Override
    public boolean getMarkOccurrencesOfTokenType(int type) {
        return type == Token.VARIABLE || type == Token.ANNOTATION || type == Token.IDENTIFIER
                || type == Token.FUNCTION;
    }

    @Override
    public boolean getShouldIndentNextLineAfter(Token t) {
        return t != null && t.length() == 1 && (t.isSingleChar(Token.SEPARATOR, '{') || t.isSingleChar(Token.SEPARATOR, '('));
    }
}
