package io.goalmanager.editor;

import javax.swing.tree.DefaultMutableTreeNode;
import javax.swing.tree.DefaultTreeModel;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import java.util.stream.Stream;

/**
 * The script files of the {@code -dbfile} folders and files as a tree: each folder with its
 * sub-folders and {@code .asl} files (folders first, then by name), each single file on its own.
 * Paths keep the spelling of their root, so a file's path names the same source the Goal Manager
 * loaded it under. {@link #refresh} scans the disk again.
 */
final class ScriptFileTreeModel extends DefaultTreeModel {
    /**
     * The user object of every node.
     *
     * @param root true for a folder or file given as a root
     */
    record FileItem(Path path, boolean directory, boolean root, String label) {
        @Override
        public String toString() {
            return label;
        }
    }

    private final DefaultMutableTreeNode rootNode;

    ScriptFileTreeModel() {
        super(new DefaultMutableTreeNode("Scripts"));
        rootNode = (DefaultMutableTreeNode) getRoot();
    }

    /** Shows these roots, scanned now. */
    void refresh(List<Path> roots) {
        rootNode.removeAllChildren();
        for (Path r : roots) {
            boolean dir = Files.isDirectory(r);
            DefaultMutableTreeNode n = new DefaultMutableTreeNode(new FileItem(r, dir, true, EditorWindow.shortPath(r)), dir);
            if (dir) {
                scan(n, r);
            }
            rootNode.add(n);
        }
        reload();
    }

    private static void scan(DefaultMutableTreeNode node, Path dir) {
        List<Path> children = new ArrayList<>();
        try (Stream<Path> s = Files.list(dir)) {
            s.forEach(children::add);
        } catch (IOException e) {
            return; // an unreadable folder shows empty
        }
        children.sort(Comparator.comparing((Path p) -> !Files.isDirectory(p))
                .thenComparing(p -> p.getFileName().toString().toLowerCase(Locale.ROOT)));
        for (Path c : children) {
            String name = c.getFileName().toString();
            if (Files.isDirectory(c)) {
                if (name.startsWith(".")) {
                    continue;
                }
                DefaultMutableTreeNode sub = new DefaultMutableTreeNode(new FileItem(c, true, false, name), true);
                scan(sub, c);
                if (sub.getChildCount() > 0) {
                    node.add(sub); // folders without scripts are noise
                }
            } else if (name.endsWith(".asl")) {
                node.add(new DefaultMutableTreeNode(new FileItem(c, false, false, name), false));
            }
        }
    }

    /** The node showing a file (by its normalised absolute path), or null. */
    DefaultMutableTreeNode nodeOf(Path file) {
        Path want = file.toAbsolutePath().normalize();
        java.util.Enumeration<?> e = rootNode.depthFirstEnumeration();
        while (e.hasMoreElements()) {
            DefaultMutableTreeNode n = (DefaultMutableTreeNode) e.nextElement();
            FileItem it = item(n);
            if (it != null && it.path().toAbsolutePath().normalize().equals(want)) {
                return n;
            }
        }
        return null;
    }

    /** Every file shown, in tree order. */
    List<Path> files() {
        List<Path> out = new ArrayList<>();
        java.util.Enumeration<?> e = rootNode.preorderEnumeration();
        while (e.hasMoreElements()) {
            FileItem it = item(e.nextElement());
            if (it != null && !it.directory()) {
                out.add(it.path());
            }
        }
        return out;
    }

    /** The item of a tree node, or null. */
    static FileItem item(Object node) {
        if (node instanceof DefaultMutableTreeNode
                && ((DefaultMutableTreeNode) node).getUserObject() instanceof FileItem) {
            return (FileItem) ((DefaultMutableTreeNode) node).getUserObject();
        }
        return null;
    }
}
