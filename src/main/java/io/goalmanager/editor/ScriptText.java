package io.goalmanager.editor;

import io.goalmanager.asl.ASLLexer;
import io.goalmanager.asl.ast.Pos;
import org.antlr.v4.runtime.CharStreams;
import org.antlr.v4.runtime.Token;

import java.util.List;

/**
 * Edits of script text that keep everything else as written (comments, layout): where a
 * definition starts and ends, removing one, inserting text after one or at the end. Definitions
 * are found from the position the loader gave them and the ASL lexer, so braces in strings and
 * comments do not confuse the search.
 */
final class ScriptText {
    private ScriptText() {
    }

    /** A range of characters, {@code start} inclusive, {@code end} exclusive. */
    record Range(int start, int end) {
    }

    /** New text and the offset of interest in it (where something was inserted or removed). */
    record Edit(String text, int offset) {
    }

    /**
     * The characters of the definition starting at {@code pos}: its whole lines, with the comment
     * lines directly above it and the newline after it.
     *
     * @throws IllegalArgumentException when no definition starts there
     */
    static Range definitionRange(String text, Pos pos) {
        TextPositions lines = new TextPositions(text);
        int at = lines.offset(pos.line(), pos.column());
        List<? extends Token> tokens = tokens(text);
        boolean bmp = text.length() == text.codePointCount(0, text.length());
        int i = 0;
        while (i < tokens.size() && charIndex(text, tokens.get(i).getStartIndex(), bmp) < at) {
            i++;
        }
        if (i >= tokens.size() || tokens.get(i).getType() != ASLLexer.LPAREN
                || charIndex(text, tokens.get(i).getStartIndex(), bmp) != at) {
            throw new IllegalArgumentException("no action definition starts at " + pos);
        }
        int start = at;
        int depth = 0;
        int end = -1;
        for (int j = i + 1; j < tokens.size() && end < 0; j++) {
            int type = tokens.get(j).getType();
            if (type == ASLLexer.LBRACE) {
                depth++;
            } else if (type == ASLLexer.RBRACE && depth > 0 && --depth == 0) {
                end = charIndex(text, tokens.get(j).getStopIndex(), bmp) + 1;
            }
        }
        if (end < 0) {
            throw new IllegalArgumentException("the action definition at " + pos + " has no end");
        }
        // whole lines: blanks before it on its first line, the rest of its last line if blank
        int line = pos.line();
        if (text.substring(lines.lineStart(line), start).isBlank()) {
            start = lines.lineStart(line);
            // the comment lines directly above describe it
            int l = line - 1;
            while (l >= 1) {
                String s = text.substring(lines.lineStart(l), lines.lineEnd(l)).strip();
                if (s.startsWith("//")) {
                    start = lines.lineStart(l--);
                } else if (s.endsWith("*/")) {
                    int k = l;
                    while (k >= 1 && !text.substring(lines.lineStart(k), lines.lineEnd(k)).contains("/*")) {
                        k--;
                    }
                    if (k < 1 || !text.substring(lines.lineStart(k), lines.lineEnd(k)).strip().startsWith("/*")) {
                        break;
                    }
                    start = lines.lineStart(k);
                    l = k - 1;
                } else {
                    break;
                }
            }
        }
        int last = lines.lineOf(end);
        if (text.substring(end, lines.lineEnd(last)).isBlank()) {
            end = Math.min(text.length(), lines.lineEnd(last) + 1);
        }
        return new Range(start, end);
    }

    /** The text without the definition at {@code pos}; the offset is where it was. */
    static Edit remove(String text, Pos pos) {
        Range r = definitionRange(text, pos);
        String before = text.substring(0, r.start());
        String after = text.substring(r.end());
        // do not leave two blank lines where the definition was
        boolean blankBefore = before.isEmpty() || before.endsWith("\n\n");
        while (blankBefore && after.startsWith("\n")) {
            after = after.substring(1);
        }
        return new Edit(before + after, before.length());
    }

    /** {@code block} inserted after the definition at {@code pos}, separated by a blank line. */
    static Edit insertAfter(String text, Pos pos, String block) {
        Range r = definitionRange(text, pos);
        String before = text.substring(0, r.end());
        String sep = before.endsWith("\n") ? "\n" : "\n\n";
        String tail = text.substring(r.end());
        String body = block.endsWith("\n") ? block : block + "\n";
        if (!tail.isEmpty() && !tail.startsWith("\n")) {
            body = body + "\n";
        }
        return new Edit(before + sep + body + tail, before.length() + sep.length());
    }

    /** {@code block} appended at the end of {@code text}, after a blank line. */
    static Edit append(String text, String block) {
        String sep = text.isEmpty() ? "" : text.endsWith("\n\n") ? "" : text.endsWith("\n") ? "\n" : "\n\n";
        String body = block.endsWith("\n") ? block : block + "\n";
        return new Edit(text + sep + body, text.length() + sep.length());
    }

    private static List<? extends Token> tokens(String text) {
        ASLLexer lexer = new ASLLexer(CharStreams.fromString(text));
        lexer.removeErrorListeners();
        return lexer.getAllTokens();
    }

    private static int charIndex(String text, int codePointIndex, boolean bmp) {
        return bmp ? codePointIndex : text.offsetByCodePoints(0, codePointIndex);
    }
}
