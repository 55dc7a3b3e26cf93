package io.goalmanager.editor;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.db.ActionEntry;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import javax.swing.event.TreeModelEvent;
import javax.swing.event.TreeModelListener;
import javax.swing.tree.DefaultMutableTreeNode;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;

class ActionTreeModelTest {
    @TempDir
    Path dir;
    private GoalManagerImpl gm;
    private ActionTreeModel model;
    private final List<String> events = new ArrayList<>();

    @BeforeEach
    void setUp() {
        gm = Fixtures.robot(dir);
        model = new ActionTreeModel(s -> Path.of(s).getFileName().toString());
        model.setEntries(gm.getActionDatabase().getEntries());
        model.addTreeModelListener(new TreeModelListener() {
            @Override
            public void treeNodesChanged(TreeModelEvent e) {
                events.add("changed");
            }

            @Override
            public void treeNodesInserted(TreeModelEvent e) {
                events.add("inserted " + e.getChildren()[0]);
            }

            @Override
            public void treeNodesRemoved(TreeModelEvent e) {
                events.add("removed " + e.getChildren()[0]);
            }

            @Override
            public void treeStructureChanged(TreeModelEvent e) {
                events.add("structure");
            }
        });
    }

    @AfterEach
    void tearDown() {
        gm.close();
    }

    private static List<String> labels(DefaultMutableTreeNode n) {
        List<String> out = new ArrayList<>();
        for (int i = 0; i < n.getChildCount(); i++) {
            out.add(n.getChildAt(i).toString());
        }
        return out;
    }

    private ActionEntry entry(String name) {
        return gm.getActionDatabase().getEntries(name).get(0);
    }

    @Test
    void groupsBySourceFilesFirstThenComponents() {
        assertThat(model.groupNodes()).extracting(Object::toString)
                .containsExactly("manipulation.asl", "navigation.asl", "tidy.asl", "BuiltinActions", "TestArm");
        assertThat(ActionTreeModel.item(model.groupNodes().get(0)).kind()).isEqualTo(ActionTreeModel.Kind.FILE);
        assertThat(ActionTreeModel.item(model.groupNodes().get(3)).kind()).isEqualTo(ActionTreeModel.Kind.COMPONENT);
        // actions in load order within their file
        assertThat(labels(model.groupNodes().get(1))).containsExactly("driveTo(?room)", "exploreTo(?room)", "returnToDock()");
        assertThat(labels(model.groupNodes().get(4))).containsExactly("grasp(?object)", "release(?object)");
    }

    @Test
    void anActionExpandsToRolesConditionsEffectsLocksAndSettings() {
        DefaultMutableTreeNode drive = model.nodeOf(entry("driveTo"));
        assertThat(ActionTreeModel.item(drive).kind()).isEqualTo(ActionTreeModel.Kind.SCRIPT);
        assertThat(labels(drive)).containsExactly("\u201cdrive to a room along a mapped route\u201d", "roles",
                "conditions", "effects", "locks", "benefit 5.0 · cost 1.0");
        assertThat(labels((DefaultMutableTreeNode) drive.getChildAt(1))).containsExactly("in   Symbol ?room");
        assertThat(labels((DefaultMutableTreeNode) drive.getChildAt(2)))
                .containsExactly("pre: at(?actor,hallway)", "overall: not(emergencyStop(?actor))");
        assertThat(labels((DefaultMutableTreeNode) drive.getChildAt(3)))
                .containsExactly("success: at(?actor,?room)", "success: not(at(?actor,hallway))");
        assertThat(labels((DefaultMutableTreeNode) drive.getChildAt(4))).containsExactly("base");
        DefaultMutableTreeNode putAway = model.nodeOf(entry("putAway"));
        assertThat(labels((DefaultMutableTreeNode) putAway.getChildAt(0)))
                .containsExactly("in   Symbol ?object", "in   Symbol ?place = shelf");
        assertThat(ActionTreeModel.item(model.nodeOf(entry("grasp"))).kind()).isEqualTo(ActionTreeModel.Kind.PRIMITIVE);
    }

    @Test
    void entriesComeAndGoOneAtATime() {
        ActionEntry drive = entry("driveTo");
        model.entryRemoved(drive);
        assertThat(model.nodeOf(drive)).isNull();
        assertThat(events).containsExactly("removed driveTo(?room)");
        model.entryAdded(drive);
        assertThat(events).endsWith("inserted driveTo(?room)");
        // back in load order, not at the end
        assertThat(labels(model.groupNodes().get(1))).first().isEqualTo("driveTo(?room)");
        model.entryAdded(drive); // a repeated event changes nothing
        assertThat(labels(model.groupNodes().get(1))).hasSize(3);
    }

    @Test
    void theLastEntryOfAGroupTakesTheGroupAlong() {
        ActionEntry tidy = entry("tidyUp");
        model.entryRemoved(tidy);
        assertThat(model.groupNodes()).extracting(Object::toString).doesNotContain("tidy.asl");
        assertThat(events).containsExactly("removed tidyUp()", "removed tidy.asl");
        model.entryAdded(tidy);
        assertThat(model.groupNodes()).extracting(Object::toString)
                .containsExactly("manipulation.asl", "navigation.asl", "tidy.asl", "BuiltinActions", "TestArm");
    }

    @Test
    void textLoadedWithoutAFileIsItsOwnGroup() {
        gm.loadScriptText("() = wave() {\n}\n", "untitled-1");
        model.entryAdded(entry("wave"));
        DefaultMutableTreeNode g = model.groupOf("untitled-1");
        assertThat(ActionTreeModel.item(g).kind()).isEqualTo(ActionTreeModel.Kind.TEXT);
        assertThat(model.groupNodes()).extracting(Object::toString)
                .containsExactly("manipulation.asl", "navigation.asl", "tidy.asl", "untitled-1", "BuiltinActions", "TestArm");
    }

    @Test
    void theFilterShowsMatchingActionsAndWholeMatchingGroups() {
        model.setFilter("TO");
        assertThat(model.groupNodes()).extracting(Object::toString).containsExactly("navigation.asl");
        assertThat(labels(model.groupNodes().get(0))).containsExactly("driveTo(?room)", "exploreTo(?room)",
                "returnToDock()");
        model.setFilter("manip");
        assertThat(labels(model.groupNodes().get(0))).containsExactly("fetch(?object, ?room)", "putAway(?object, ?place)");
        // entries added while filtered show only when they match
        gm.loadScriptText("() = manipulate() {\n}\n() = other() {\n}\n", "untitled-2");
        model.entryAdded(entry("manipulate"));
        model.entryAdded(entry("other"));
        assertThat(model.nodeOf(entry("manipulate"))).isNotNull();
        assertThat(model.nodeOf(entry("other"))).isNull();
        model.setFilter("");
        assertThat(model.nodeOf(entry("other"))).isNotNull();
    }
}
