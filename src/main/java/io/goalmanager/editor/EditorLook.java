package io.goalmanager.editor;

import io.goalmanager.action.ActionStatus;
import io.goalmanager.goal.GoalStatus;
import org.fife.ui.rsyntaxtextarea.Style;
import org.fife.ui.rsyntaxtextarea.SyntaxScheme;
import org.fife.ui.rsyntaxtextarea.Token;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Component;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Path2D;
import java.awt.geom.RoundRectangle2D;
import javax.swing.Icon;

/**
 * Colours, the ASL syntax scheme and small painted icons of the editor (painted, so the jar needs
 * no image files and they scale with the font). Everything here is immutable.
 */
final class EditorLook {
    static final Color BLUE = new Color(0x1f5fbf);
    static final Color TEAL = new Color(0x00838f);
    static final Color GREEN = new Color(0x2e7d32);
    static final Color RED = new Color(0xc62828);
    static final Color ORANGE = new Color(0xef6c00);
    static final Color PURPLE = new Color(0x6a1b9a);
    static final Color GREY = new Color(0x757575);
    static final Color AMBER = new Color(0xf9a825);
    static final Color BROWN = new Color(0x8d6e63);

    private EditorLook() {
    }

    /** The highlighting of ASL token types on a light background, based on {@code base}. */
    static SyntaxScheme aslScheme(SyntaxScheme base, Font font) {
        SyntaxScheme s = (SyntaxScheme) base.clone();
        Font bold = font.deriveFont(Font.BOLD);
        Font italic = font.deriveFont(Font.ITALIC);
        set(s, Token.RESERVED_WORD, new Color(0x0d47a1), bold);
        set(s, Token.RESERVED_WORD_2, new Color(0x7b1fa2), bold);
        set(s, Token.PREPROCESSOR, TEAL, bold);
        set(s, Token.FUNCTION, new Color(0x004d40), bold);
        set(s, Token.VARIABLE, new Color(0xad1457), null);
        set(s, Token.ANNOTATION, new Color(0xbf5f00), null);
        set(s, Token.DATA_TYPE, new Color(0x1565c0), null);
        set(s, Token.LITERAL_CHAR, new Color(0x9e6a00), bold);
        set(s, Token.LITERAL_BOOLEAN, new Color(0x0d47a1), bold);
        set(s, Token.LITERAL_NUMBER_DECIMAL_INT, new Color(0x1b5e20), null);
        set(s, Token.LITERAL_NUMBER_FLOAT, new Color(0x1b5e20), null);
        set(s, Token.LITERAL_STRING_DOUBLE_QUOTE, new Color(0x2e7d32), null);
        set(s, Token.COMMENT_EOL, new Color(0x808080), italic);
        set(s, Token.COMMENT_MULTILINE, new Color(0x808080), italic);
        set(s, Token.OPERATOR, new Color(0x37474f), null);
        set(s, Token.SEPARATOR, new Color(0x37474f), null);
        set(s, Token.IDENTIFIER, new Color(0x212121), null);
        set(s, Token.ERROR_CHAR, RED, bold);
        return s;
    }

    private static void set(SyntaxScheme s, int type, Color fg, Font font) {
        Style st = s.getStyle(type) == null ? new Style() : (Style) s.getStyle(type).clone();
        st.foreground = fg;
        st.font = font;
        s.setStyle(type, st);
    }

    /** Green for success, red for failure, orange while running, grey when cancelled. */
    static Color color(GoalStatus s) {
        switch (s) {
            case SUCCEEDED:
                return GREEN;
            case FAILED:
                return RED;
            case ACTIVE:
                return ORANGE;
            case SUSPENDED:
                return AMBER;
            case CANCELED:
                return GREY;
            default:
                return BLUE;
        }
    }

    static Color color(ActionStatus s) {
        if (s == ActionStatus.SUCCESS) {
            return GREEN;
        }
        if (s.isFailure()) {
            return RED;
        }
        if (s == ActionStatus.CANCEL) {
            return GREY;
        }
        if (s == ActionStatus.SUSPEND) {
            return AMBER;
        }
        if (s == ActionStatus.PROGRESS || s == ActionStatus.VERIFYING_EFFECTS || s == ActionStatus.APPROVED) {
            return ORANGE;
        }
        return BLUE;
    }

    // ------------------------------------------------------------------ icons

    /** A filled circle of a colour. */
    static Icon dot(Color c) {
        return new Painted(12, (g, x, y) -> {
            g.setColor(c);
            g.fillOval(x + 2, y + 2, 9, 9);
            g.setColor(c.darker());
            g.drawOval(x + 2, y + 2, 9, 9);
        });
    }

    /** A rounded square with a letter: the kinds of tree nodes. */
    static Icon badge(String letter, Color c) {
        return new Painted(16, (g, x, y) -> {
            g.setColor(c);
            g.fill(new RoundRectangle2D.Float(x + 1, y + 1, 14, 14, 5, 5));
            g.setColor(Color.WHITE);
            g.setFont(new Font(Font.SANS_SERIF, Font.BOLD, 10));
            FontMetrics fm = g.getFontMetrics();
            g.drawString(letter, x + 8 - fm.stringWidth(letter) / 2f, y + 8 + (fm.getAscent() - fm.getDescent()) / 2f);
        });
    }

    /** A page with a folded corner. */
    static Icon file(Color c) {
        return new Painted(16, (g, x, y) -> {
            Path2D p = new Path2D.Float();
            p.moveTo(x + 3, y + 1);
            p.lineTo(x + 10, y + 1);
            p.lineTo(x + 13, y + 4);
            p.lineTo(x + 13, y + 15);
            p.lineTo(x + 3, y + 15);
            p.closePath();
            g.setColor(Color.WHITE);
            g.fill(p);
            g.setColor(c);
            g.setStroke(new BasicStroke(1.2f));
            g.draw(p);
            g.drawLine(x + 5, y + 7, x + 11, y + 7);
            g.drawLine(x + 5, y + 10, x + 11, y + 10);
            g.drawLine(x + 5, y + 13, x + 9, y + 13);
        });
    }

    /** A folder. */
    static Icon folder() {
        return new Painted(16, (g, x, y) -> {
            Color c = new Color(0xe0a526);
            g.setColor(c);
            g.fillRoundRect(x + 1, y + 3, 6, 4, 2, 2);
            g.fillRoundRect(x + 1, y + 5, 14, 9, 2, 2);
            g.setColor(c.darker());
            g.drawRoundRect(x + 1, y + 5, 14, 9, 2, 2);
        });
    }

    /** How an icon paints itself at x, y. */
    @FunctionalInterface
    private interface Painter {
        void paint(Graphics2D g, int x, int y);
    }

    /** An antialiased icon drawn by code. */
    private static final class Painted implements Icon {
        private final int size;
        private final Painter painter;

        Painted(int size, Painter painter) {
            this.size = size;
            this.painter = painter;
        }

        @Override
        public void paintIcon(Component c, Graphics g, int x, int y) {
            Graphics2D g2 = (Graphics2D) g.create();
            try {
                g2.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
                g2.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
                painter.paint(g2, x, y);
            } finally {
                g2.dispose();
            }
        }

        @Override
        public int getIconWidth() {
            return size;
        }

        @Override
        public int getIconHeight() {
            return 16;
        }
    }
}
