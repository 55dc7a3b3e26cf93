package io.goalmanager.editor;

import io.goalmanager.GoalManagerImpl;

import javax.swing.JFrame;
import javax.swing.SwingUtilities;
import java.awt.GraphicsEnvironment;
import java.awt.HeadlessException;
import java.lang.reflect.InvocationTargetException;
import java.util.concurrent.atomic.AtomicReference;

/**
 * The Goal Manager GUI/Editor ({@code docs/editor.md}): a window showing the Action Database, the
 * script files and a script editor with live error markers, a goal viewer and the belief.
 *
 * <pre>{@code
 * GoalManagerEditor editor = GoalManagerEditor.open(gm, () -> System.out.println("closed"));
 * }</pre>
 *
 * <p>The window is made and used on the Swing event dispatch thread; the methods here may be
 * called from any thread. The window does not close the Goal Manager: its owner does.
 */
public final class GoalManagerEditor {
    private final EditorWindow window;

    /** Why the editor cannot open when its optional dependency is missing. */
    public static final String RSYNTAXTEXTAREA_MISSING = "the Goal Manager editor needs RSyntaxTextArea on the class "
            + "path: add the dependency com.fifesoft:rsyntaxtextarea:3.6.0 (see docs/embedding.md, optional features)";

    private GoalManagerEditor(EditorWindow window) {
        this.window = window;
    }

    /**
     * Opens the editor window on a Goal Manager and returns once it is showing.
     *
     * @param onClosed run (on the event dispatch thread) once the window has closed and removed
     *                 its listeners from the Goal Manager
     * @throws HeadlessException when there is no display
     * @throws IllegalStateException when RSyntaxTextArea (an optional dependency) is not on the class path
     */
    public static GoalManagerEditor open(GoalManagerImpl gm, Runnable onClosed) {
        if (!rSyntaxTextAreaPresent(GoalManagerEditor.class.getClassLoader())) {
            throw new IllegalStateException(RSYNTAXTEXTAREA_MISSING);
        }
        if (GraphicsEnvironment.isHeadless()) {
            throw new HeadlessException("the Goal Manager editor needs a display (is DISPLAY set?)");
        }
        EditorWindow w = onEdt(() -> {
            EditorWindow win = new EditorWindow(gm, EditorDialogs.swing(), onClosed);
            win.setVisible(true);
            return win;
        });
        return new GoalManagerEditor(w);
    }

    /** True when RSyntaxTextArea, an optional dependency of the library, can be loaded. */
    static boolean rSyntaxTextAreaPresent(ClassLoader loader) {
        try {
            Class.forName("org.fife.ui.rsyntaxtextarea.RSyntaxTextArea", false, loader);
            return true;
        } catch (ClassNotFoundException | LinkageError e) {
            return false;
        }
    }

    /** The window (for embedding or screenshots); use it on the event dispatch thread. */
    public JFrame getFrame() {
        return window;
    }

    /** True until the window has closed. */
    public boolean isOpen() {
        return onEdt(window::isDisplayable);
    }

    /** Closes the window without asking about unsaved changes. */
    public void close() {
        onEdt(() -> {
            window.closeNow();
            return null;
        });
    }

    /** Runs on the event dispatch thread and waits for the result. */
    static <T> T onEdt(java.util.function.Supplier<T> task) {
        if (SwingUtilities.isEventDispatchThread()) {
            return task.get();
        }
        AtomicReference<T> result = new AtomicReference<>();
        try {
            SwingUtilities.invokeAndWait(() -> result.set(task.get()));
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted while waiting for the event dispatch thread", e);
        } catch (InvocationTargetException e) {
            Throwable c = e.getCause();
            if (c instanceof RuntimeException) {
                throw (RuntimeException) c;
            }
            if (c instanceof Error) {
                throw (Error) c;
            }
            throw new IllegalStateException(c);
        }
        return result.get();
    }
}
