package io.goalmanager.editor;

import io.goalmanager.db.ActionEntry;
import org.fife.ui.rsyntaxtextarea.AbstractTokenMakerFactory;
import org.fife.ui.rsyntaxtextarea.ErrorStrip;
import org.fife.ui.rsyntaxtextarea.RSyntaxDocument;
import org.fife.ui.rsyntaxtextarea.RSyntaxTextArea;
import org.fife.ui.rsyntaxtextarea.folding.CurlyFoldParser;
import org.fife.ui.rsyntaxtextarea.folding.FoldParserManager;
import org.fife.ui.rtextarea.RTextScrollPane;

import javax.swing.JPanel;
import javax.swing.SwingUtilities;
import javax.swing.event.DocumentEvent;
import javax.swing.event.DocumentListener;
import javax.swing.text.BadLocationException;
import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Font;
import java.awt.Rectangle;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;

/**
 * One open script in the editor: an RSyntaxTextArea with ASL highlighting, line numbers, code
 * folding, bracket matching and live error markers (squiggles, error strip, problem list).
 *
 * <p>A tab shows a script file ({@link Kind#FILE}), text that has no file yet
 * ({@link Kind#UNTITLED}: a new action, a duplicate of an action without a file), or a definition
 * to read only ({@link Kind#READ_ONLY}: a primitive). Lines end with {@code \n} in the editor; a
 * file that used {@code \r\n} gets them back when saved.
 */
final class ScriptTab extends JPanel {
    /** What the tab shows. */
    enum Kind { FILE, UNTITLED, READ_ONLY }

    private final RSyntaxTextArea area;
    private final RTextScrollPane scroll;
    private final List<Runnable> listeners = new CopyOnWriteArrayList<>();
    private Kind kind;
    private Path file;
    private String source;
    private String title;
    private boolean crlf;
    private boolean dirty;
    private boolean loading;
    private List<ProblemMarker> problems = List.of();
    private ActionEntry replaces;

    /**
     * @param source the name the text is checked and loaded under (a file's source name, or
     *               {@code untitled-N})
     * @param checks the live checks, or null for a read-only tab
     */
    ScriptTab(Kind kind, Path file, String source, String title, String text, ScriptChecks checks) {
        super(new BorderLayout());
        this.kind = kind;
        this.file = file;
        this.source = source;
        this.title = title;
        // the fold parser registry of RSyntaxTextArea is process-wide; the mapping is the same every time
        if (FoldParserManager.get().getFoldParser(AslTokenMaker.SYNTAX_STYLE) == null) {
            FoldParserManager.get().addFoldParserMapping(AslTokenMaker.SYNTAX_STYLE, new CurlyFoldParser(true, false));
        }
        // a token maker factory of our own instead of the process-wide default one
        AbstractTokenMakerFactory factory = new AbstractTokenMakerFactory() {
            @Override
            protected void initTokenMakerMap() {
                putMapping(AslTokenMaker.SYNTAX_STYLE, AslTokenMaker.class.getName(), AslTokenMaker.class.getClassLoader());
            }
        };
        RSyntaxDocument doc = new RSyntaxDocument(factory, AslTokenMaker.SYNTAX_STYLE);
        area = new RSyntaxTextArea(doc, null, 20, 80);
        area.setName("scriptText");
        area.setSyntaxEditingStyle(AslTokenMaker.SYNTAX_STYLE);
        area.setFont(new Font(Font.MONOSPACED, Font.PLAIN, 13));
        area.setSyntaxScheme(EditorLook.aslScheme(area.getSyntaxScheme(), area.getFont()));
        area.setCodeFoldingEnabled(true);
        area.setAntiAliasingEnabled(true);
        area.setTabSize(4);
        area.setTabsEmulated(true);
        area.setMarkOccurrences(true);
        area.setAutoIndentEnabled(true);
        area.setCloseCurlyBraces(true);
        area.setBracketMatchingEnabled(true);
        area.setPaintMatchedBracketPair(true);
        area.setHighlightCurrentLine(true);
        area.setCurrentLineHighlightColor(new Color(0xf3f7fd));
        setText(text);
        if (checks != null) {
            area.setParserDelay(300); // the check runs once the user pauses typing for 300 ms
            area.addParser(new AslParser(checks, () -> this.source, this::setProblems));
        }
        if (kind == Kind.READ_ONLY) {
            area.setEditable(false);
            area.setBackground(new Color(0xf7f7f7));
            area.setHighlightCurrentLine(false);
        }
        doc.addDocumentListener(new DocumentListener() {
            @Override
            public void insertUpdate(DocumentEvent e) {
                edited();
            }

            @Override
            public void removeUpdate(DocumentEvent e) {
                edited();
            }

            @Override
            public void changedUpdate(DocumentEvent e) {
            }
        });
        scroll = new RTextScrollPane(area, true);
        scroll.setFoldIndicatorEnabled(true);
        scroll.setBorder(null);
        add(scroll, BorderLayout.CENTER);
        if (checks != null) {
            add(new ErrorStrip(area), BorderLayout.LINE_END);
        }
    }

    private void edited() {
        if (!loading && !dirty) {
            dirty = true;
            fire();
        }
    }

    private void fire() {
        for (Runnable r : listeners) {
            r.run();
        }
    }

    /** Told when the title, the dirty flag or the problems change. */
    void addChangeListener(Runnable r) {
        listeners.add(r);
    }

    RSyntaxTextArea textArea() {
        return area;
    }

    RTextScrollPane scrollPane() {
        return scroll;
    }

    Kind kind() {
        return kind;
    }

    /** The file shown, or null. */
    Path file() {
        return file;
    }

    /** The name the text is checked and loaded under. */
    String source() {
        return source;
    }

    /** The title without the unsaved mark. */
    String title() {
        return title;
    }

    /** The title shown on the tab: with {@code *} when there are unsaved changes. */
    String displayTitle() {
        return (dirty ? "*" : "") + title;
    }

    boolean isDirty() {
        return dirty;
    }

    /** The text with {@code \n} line ends. */
    String text() {
        return area.getText();
    }

    /** The text as it is written to the file (the file's own line ends). */
    String textForFile() {
        return crlf ? area.getText().replace("\n", "\r\n") : area.getText();
    }

    /** Replaces the whole text as freshly loaded: not dirty, no undo history. */
    void setText(String text) {
        crlf = text.contains("\r\n");
        loading = true;
        try {
            area.setText(text.replace("\r\n", "\n"));
            area.discardAllEdits();
            area.setCaretPosition(0);
        } finally {
            loading = false;
        }
        if (dirty) {
            dirty = false;
            fire();
        }
    }

    /**
     * Replaces the whole text by an edit the user can undo (a duplicate inserted, a definition
     * deleted), then puts the caret at {@code caret}. The tab becomes dirty.
     */
    void edit(String text, int caret) {
        area.beginAtomicEdit();
        try {
            area.setText(text);
        } finally {
            area.endAtomicEdit();
        }
        area.setCaretPosition(Math.max(0, Math.min(caret, area.getDocument().getLength())));
        showCaretNearTop();
    }

    /** Marks the text saved (as {@code file} under {@code source} for a tab that had no file). */
    void saved(Path file, String source, String title) {
        this.file = file;
        this.source = source;
        this.title = title;
        if (kind == Kind.UNTITLED) {
            kind = Kind.FILE;
        }
        dirty = false;
        fire();
    }

    /** The tab edits this entry (of a source without a file): loading or saving the tab replaces it. */
    void replaces(ActionEntry entry) {
        this.replaces = entry;
    }

    /** The entry the tab replaces when loaded or saved, or null. */
    ActionEntry replaced() {
        return replaces;
    }

    /** The last problems the live check found, in position order. */
    List<ProblemMarker> problems() {
        return problems;
    }

    private void setProblems(List<ProblemMarker> p) {
        problems = List.copyOf(p);
        fire();
    }

    /** Checks the text now instead of after the typing pause. */
    void checkNow() {
        if (area.getParserCount() > 0) {
            area.forceReparsing(area.getParser(0));
        }
    }

    /** Puts the caret at a 1-based line and column and scrolls there. */
    void goTo(int line, int column) {
        TextPositions pos = new TextPositions(area.getText());
        area.setCaretPosition(pos.offset(line, Math.max(1, column)));
        showCaretNearTop();
        area.requestFocusInWindow();
    }

    private void showCaretNearTop() {
        SwingUtilities.invokeLater(() -> {
            try {
                Rectangle r = area.modelToView2D(area.getCaretPosition()).getBounds();
                int h = scroll.getViewport().getExtentSize().height;
                r.height = Math.max(r.height, h * 2 / 3); // some of what follows in view too
                area.scrollRectToVisible(r);
            } catch (BadLocationException | NullPointerException e) {
                // not laid out yet: the caret position is enough
            }
        });
    }

    /** The 1-based line and column of the caret. */
    int[] caretLineColumn() {
        int dot = area.getCaretPosition();
        int line = area.getDocument().getDefaultRootElement().getElementIndex(dot);
        int start = area.getDocument().getDefaultRootElement().getElement(line).getStartOffset();
        return new int[] {line + 1, dot - start + 1};
    }
}
