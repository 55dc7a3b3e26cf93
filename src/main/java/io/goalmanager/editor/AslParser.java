package io.goalmanager.editor;

import org.fife.ui.rsyntaxtextarea.RSyntaxDocument;
import org.fife.ui.rsyntaxtextarea.parser.AbstractParser;
import org.fife.ui.rsyntaxtextarea.parser.DefaultParseResult;
import org.fife.ui.rsyntaxtextarea.parser.DefaultParserNotice;
import org.fife.ui.rsyntaxtextarea.parser.ParseResult;
import org.fife.ui.rsyntaxtextarea.parser.ParserNotice;

import javax.swing.text.BadLocationException;
import javax.swing.text.Element;
import java.util.List;
import java.util.function.Consumer;
import java.util.function.Supplier;

/**
 * Checks the text being edited with the real ASL loader whenever the user pauses typing
 * (RSyntaxTextArea calls it after its parser delay): errors and warnings become squiggles at
 * their line and column, marks in the error strip, and the tab's problem list.
 */
final class AslParser extends AbstractParser {
    private final ScriptChecks checks;
    private final Supplier<String> source;
    private final Consumer<List<ProblemMarker>> listener;

    /**
     * @param source   the name the text is checked under (its file path)
     * @param listener told of every result, on the thread that parses (the event dispatch thread)
     */
    AslParser(ScriptChecks checks, Supplier<String> source, Consumer<List<ProblemMarker>> listener) {
        this.checks = checks;
        this.source = source;
        this.listener = listener;
    }

    @Override
    public ParseResult parse(RSyntaxDocument doc, String style) {
        DefaultParseResult result = new DefaultParseResult(this);
        long start = System.currentTimeMillis();
        Element root = doc.getDefaultRootElement();
        result.setParsedLines(0, root.getElementCount() - 1);
        String text;
        try {
            text = doc.getText(0, doc.getLength());
        } catch (BadLocationException e) {
            result.setError(e);
            return result;
        }
        List<ProblemMarker> markers = checks.check(text, source.get());
        for (ProblemMarker m : markers) {
            DefaultParserNotice n = new DefaultParserNotice(this, m.message(), root.getElementIndex(m.offset()), m.offset(),
                    Math.max(1, m.length()));
            n.setLevel(m.isError() ? ParserNotice.Level.ERROR : ParserNotice.Level.WARNING);
            n.setToolTipText(m.line() + ":" + m.column() + ": " + m.message());
            result.addNotice(n);
        }
        result.setParseTime(System.currentTimeMillis() - start);
        listener.accept(markers);
        return result;
    }
}
