package io.goalmanager.editor;

import javax.swing.JFileChooser;
import javax.swing.JOptionPane;
import javax.swing.filechooser.FileNameExtensionFilter;
import java.awt.Component;
import java.nio.file.Path;

/**
 * The questions the editor asks the user. The window uses {@link #swing()}; tests answer them
 * without dialogs.
 */
interface EditorDialogs {
    /** A file to write, or null when the user cancels. */
    Path saveFile(Component parent, String title, Path suggestion);

    /** A file (or folder when {@code folder}) to open, or null when the user cancels. */
    Path openFile(Component parent, String title, Path start, boolean folder);

    /** The index of the option chosen, or -1 when the dialog is closed. */
    int choose(Component parent, String title, String message, String... options);

    /** A line of text, or null when the user cancels. */
    String input(Component parent, String title, String message, String initial);

    /** Tells the user something went wrong. */
    void error(Component parent, String title, String message);

    /** Dialogs of Swing: file choosers and option panes. */
    static EditorDialogs swing() {
        return new EditorDialogs() {
            @Override
            public Path saveFile(Component parent, String title, Path suggestion) {
                JFileChooser c = chooser(title, suggestion, false);
                if (suggestion != null) {
                    c.setSelectedFile(suggestion.toAbsolutePath().toFile());
                }
                if (c.showSaveDialog(parent) != JFileChooser.APPROVE_OPTION) {
                    return null;
                }
                Path p = c.getSelectedFile().toPath();
                return p.getFileName().toString().contains(".") ? p : p.resolveSibling(p.getFileName() + ".asl");
            }

            @Override
            public Path openFile(Component parent, String title, Path start, boolean folder) {
                JFileChooser c = chooser(title, start, folder);
                return c.showOpenDialog(parent) == JFileChooser.APPROVE_OPTION ? c.getSelectedFile().toPath() : null;
            }

            private JFileChooser chooser(String title, Path start, boolean folder) {
                JFileChooser c = new JFileChooser(start == null ? null
                        : (start.toFile().isDirectory() ? start : start.toAbsolutePath().getParent()).toFile());
                c.setDialogTitle(title);
                if (folder) {
                    c.setFileSelectionMode(JFileChooser.DIRECTORIES_ONLY);
                } else {
                    c.setFileFilter(new FileNameExtensionFilter("ASL scripts (*.asl)", "asl"));
                }
                return c;
            }

            @Override
            public int choose(Component parent, String title, String message, String... options) {
                return JOptionPane.showOptionDialog(parent, message, title, JOptionPane.DEFAULT_OPTION,
                        JOptionPane.QUESTION_MESSAGE, null, options, options[0]);
            }

            @Override
            public String input(Component parent, String title, String message, String initial) {
                Object r = JOptionPane.showInputDialog(parent, message, title, JOptionPane.PLAIN_MESSAGE, null, null, initial);
                return r == null ? null : r.toString();
            }

            @Override
            public void error(Component parent, String title, String message) {
                JOptionPane.showMessageDialog(parent, message, title, JOptionPane.ERROR_MESSAGE);
            }
        };
    }
}
