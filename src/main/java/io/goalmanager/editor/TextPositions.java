package io.goalmanager.editor;

import java.util.Arrays;

/**
 * Line and column (1-based, in code points as ANTLR counts them) to character offsets of one text,
 * and back. Lines end at {@code '\n'}.
 */
final class TextPositions {
    private final String text;
    private final int[] lineStarts;

    TextPositions(String text) {
        this.text = text;
        int n = 1;
        for (int i = 0; i < text.length(); i++) {
            if (text.charAt(i) == '\n') {
                n++;
            }
        }
        lineStarts = new int[n];
        int l = 1;
        for (int i = 0; i < text.length(); i++) {
            if (text.charAt(i) == '\n') {
                lineStarts[l++] = i + 1;
            }
        }
    }

    int lineCount() {
        return lineStarts.length;
    }

    /** Offset of the first character of a 1-based line (clamped to the text). */
    int lineStart(int line) {
        int l = Math.max(1, Math.min(line, lineStarts.length));
        return lineStarts[l - 1];
    }

    /** Offset just after the last character of a 1-based line, before its newline. */
    int lineEnd(int line) {
        int l = Math.max(1, Math.min(line, lineStarts.length));
        return l < lineStarts.length ? lineStarts[l] - 1 : text.length();
    }

    /** Offset of a 1-based line and column; a column past the end of its line gives the line's end. */
    int offset(int line, int column) {
        int start = lineStart(line);
        int end = lineEnd(line);
        int o = start;
        for (int c = 1; c < column && o < end; c++) {
            o += Character.charCount(text.codePointAt(o));
        }
        return Math.min(o, end);
    }

    /** The 1-based line holding an offset. */
    int lineOf(int offset) {
        int i = Arrays.binarySearch(lineStarts, offset);
        return i >= 0 ? i + 1 : -i - 1;
    }
}
