package io.goalmanager.editor;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.asl.AslLoader;
import io.goalmanager.asl.LoadResult;
import io.goalmanager.asl.ast.ActionDefinition;
import io.goalmanager.db.ActionEntry;
import io.goalmanager.db.ScriptEntry;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import javax.swing.tree.DefaultMutableTreeNode;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

/** The editor's operations on files and the Action Database, without a screen. */
class EditorWorkspaceTest {
    @TempDir
    Path dir;
    private GoalManagerImpl gm;
    private EditorWorkspace ws;
    private Path root;

    @BeforeEach
    void setUp() {
        gm = Fixtures.robot(dir);
        root = dir.resolve("robot");
        ws = new EditorWorkspace(gm);
    }

    @AfterEach
    void tearDown() {
        gm.close();
    }

    private List<String> names() {
        return gm.getActionDatabase().getEntries().stream().map(ActionEntry::getName).toList();
    }

    private ScriptEntry script(String name) {
        return (ScriptEntry) gm.getActionDatabase().getEntries(name).get(0);
    }

    @Test
    void theRootsAreTheDbFilesAndTheFileTreeShowsTheirScripts() {
        assertThat(ws.roots()).containsExactly(root);
        ScriptFileTreeModel files = new ScriptFileTreeModel();
        files.refresh(ws.roots());
        assertThat(files.files()).containsExactly(root.resolve("tasks/tidy.asl"), root.resolve("manipulation.asl"),
                root.resolve("navigation.asl")); // folders first, then files by name
        DefaultMutableTreeNode tasks = (DefaultMutableTreeNode) ((DefaultMutableTreeNode) files.getRoot())
                .getChildAt(0).getChildAt(0);
        assertThat(ScriptFileTreeModel.item(tasks).directory()).isTrue();
        assertThat(files.nodeOf(dir.resolve("robot/../robot/navigation.asl"))).isNotNull();
    }

    @Test
    void aFileIsKnownUnderTheSourceNameItWasLoadedWith() {
        Path nav = root.resolve("navigation.asl");
        assertThat(ws.sourceOf(nav.toAbsolutePath())).isEqualTo(script("driveTo").getSource());
        assertThat(ws.isLoaded(nav)).isTrue();
        assertThat(ws.fileOf(script("driveTo"))).contains(Path.of(script("driveTo").getSource()));
        assertThat(ws.fileOf(gm.getActionDatabase().getEntries("grasp").get(0))).isEmpty();
    }

    @Test
    void unloadingAndLoadingAFile() {
        Path nav = root.resolve("navigation.asl");
        assertThat(ws.unload(ws.sourceOf(nav))).isEqualTo(3);
        assertThat(names()).doesNotContain("driveTo", "exploreTo", "returnToDock");
        assertThat(ws.isLoaded(nav)).isFalse();
        LoadResult r = ws.loadFile(nav);
        assertThat(r.ok()).isTrue();
        assertThat(names()).contains("driveTo", "exploreTo", "returnToDock");
        assertThat(ws.isLoaded(nav)).isTrue();
        // loading again replaces, never doubles
        ws.loadFile(nav);
        assertThat(gm.getActionDatabase().getEntries("driveTo")).hasSize(1);
        assertThat(ws.roots()).containsExactly(root); // loading a file does not make it a root
    }

    @Test
    void removingAnEntryLeavesItsFileAlone() throws Exception {
        Path nav = root.resolve("navigation.asl");
        String before = Files.readString(nav);
        assertThat(ws.removeEntry(script("exploreTo"))).isTrue();
        assertThat(names()).doesNotContain("exploreTo").contains("driveTo");
        assertThat(Files.readString(nav)).isEqualTo(before);
    }

    @Test
    void savingWritesTheTextAsItIsAndReloads() throws Exception {
        Path nav = root.resolve("navigation.asl");
        String text = Files.readString(nav).replace("returnToDock", "goHome");
        EditorWorkspace.SaveResult r = ws.saveFile(nav, text);
        assertThat(r.loaded()).isTrue();
        assertThat(Files.readString(nav)).isEqualTo(text); // comments and layout kept
        assertThat(names()).contains("goHome").doesNotContain("returnToDock");
    }

    @Test
    void savingTextWithAnErrorWritesItButKeepsTheLoadedEntries() throws Exception {
        Path nav = root.resolve("navigation.asl");
        String broken = Files.readString(nav).replace("op:sleep(100);", "op:sleep(100;");
        EditorWorkspace.SaveResult r = ws.saveFile(nav, broken);
        assertThat(r.written()).isTrue();
        assertThat(r.loaded()).isFalse();
        assertThat(r.load().errors()).isNotEmpty();
        assertThat(Files.readString(nav)).isEqualTo(broken);
        assertThat(names()).contains("returnToDock");
        assertThat(ws.lastResult(nav).ok()).isFalse();
    }

    @Test
    void deletingADefinitionFromItsFile() throws Exception {
        Path nav = root.resolve("navigation.asl");
        ScriptText.Edit e = EditorWorkspace.deleteDefinition(script("exploreTo"), Files.readString(nav));
        assertThat(e.text()).doesNotContain("exploreTo").doesNotContain("Explore towards")
                .contains("// Drive along a known route").contains("returnToDock");
        assertThat(ws.saveFile(nav, e.text()).loaded()).isTrue();
        assertThat(names()).doesNotContain("exploreTo").contains("driveTo", "returnToDock");
    }

    @Test
    void aNewActionFromTheTemplateLoads() {
        String name = ws.newActionName();
        assertThat(name).isEqualTo("newAction");
        LoadResult r = ws.loadText(EditorWorkspace.template(name), ws.newUntitledSource());
        assertThat(r.problems()).isEmpty();
        assertThat(r.definitions()).extracting(ActionDefinition::name).containsExactly("newAction");
        assertThat(script("newAction").getSource()).isEqualTo("untitled-1");
        assertThat(ws.newActionName()).isEqualTo("newAction2");
        assertThat(ws.newUntitledSource()).isEqualTo("untitled-2");
    }

    @Test
    void aDuplicateGetsAFreshNameAndSitsAfterTheOriginal() throws Exception {
        assumeTrue(Fixtures.writerAvailable(), "AslWriter is not implemented in this build yet");
        Path nav = root.resolve("navigation.asl");
        String name = ws.copyName("driveTo");
        assertThat(name).isEqualTo("driveToCopy");
        ScriptText.Edit e = EditorWorkspace.duplicate(script("driveTo"), name, Files.readString(nav));
        LoadResult back = new AslLoader().load(e.text(), "n.asl");
        assertThat(back.ok()).isTrue();
        assertThat(back.definitions()).extracting(ActionDefinition::name)
                .containsExactly("driveTo", "driveToCopy", "exploreTo", "returnToDock");
        assertThat(back.definitions().get(1)).isEqualTo(EditorWorkspace.renamed(script("driveTo").getDefinition(),
                "driveToCopy"));
        assertThat(e.text().substring(e.offset())).startsWith("() = driveToCopy");
        assertThat(ws.saveFile(nav, e.text()).loaded()).isTrue();
        assertThat(ws.copyName("driveTo")).isEqualTo("driveToCopy2");
    }

    @Test
    void exportWritesTheDefinitionsThroughAslWriterAndLeavesPrimitivesOut() throws Exception {
        assumeTrue(Fixtures.writerAvailable(), "AslWriter is not implemented in this build yet");
        Path out = dir.resolve("export/picked.asl");
        EditorWorkspace.ExportResult r = ws.export(List.of(script("fetch"), script("driveTo"),
                gm.getActionDatabase().getEntries("grasp").get(0)), out);
        assertThat(r.written()).isEqualTo(2);
        assertThat(r.skipped()).extracting(ActionEntry::getName).containsExactly("grasp");
        LoadResult back = new AslLoader().load(out);
        assertThat(back.ok()).isTrue();
        assertThat(back.definitions()).containsExactly(script("fetch").getDefinition(), script("driveTo").getDefinition());
        assertThatThrownBy(() -> ws.export(List.of(gm.getActionDatabase().getEntries("grasp").get(0)), out))
                .isInstanceOf(IllegalArgumentException.class);
    }

    @Test
    void savingDefinitionsOfANewTabThroughAslWriter() throws Exception {
        assumeTrue(Fixtures.writerAvailable(), "AslWriter is not implemented in this build yet");
        String source = ws.newUntitledSource();
        ws.loadText(EditorWorkspace.template("wave"), source);
        Path file = root.resolve("gestures.asl");
        EditorWorkspace.SaveResult r = ws.saveDefinitions(EditorWorkspace.template("wave"), source, file, true);
        assertThat(r.loaded()).isTrue();
        assertThat(gm.getActionDatabase().getEntries("wave")).singleElement()
                .extracting(ActionEntry::getSource).isEqualTo(file.toString());
        // appended to an existing file, which keeps what it had
        Path nav = root.resolve("navigation.asl");
        String before = Files.readString(nav);
        assertThat(ws.saveDefinitions(EditorWorkspace.template("bow"), null, nav, true).loaded()).isTrue();
        assertThat(Files.readString(nav)).startsWith(before);
        assertThat(names()).contains("bow", "driveTo");
        // text with an error is not written
        EditorWorkspace.SaveResult bad = ws.saveDefinitions("() = x( {", null, root.resolve("bad.asl"), false);
        assertThat(bad.written()).isFalse();
        assertThat(bad.load().errors()).isNotEmpty();
        assertThat(root.resolve("bad.asl")).doesNotExist();
    }

    @Test
    void aPrimitiveReadsAsAslWithAComment() {
        assumeTrue(Fixtures.writerAvailable(), "AslWriter is not implemented in this build yet");
        String text = EditorWorkspace.definitionText(gm.getActionDatabase().getEntries("release").get(0));
        assertThat(text).startsWith("// Primitive action: Java method io.goalmanager.editor.TestArm.release(Symbol)");
        LoadResult back = new AslLoader().load(text, "p.asl");
        assertThat(back.ok()).isTrue();
        assertThat(back.definitions().get(0).name()).isEqualTo("release");
        assertThat(back.definitions().get(0).conditions()).hasSize(1);
    }

    @Test
    void creatingAFile() {
        Path f = root.resolve("new/more.asl");
        assertThat(ws.createFile(f)).isTrue();
        assertThat(f).exists().isEmptyFile();
        assertThat(ws.createFile(f)).isFalse();
        assertThat(ws.addRoot(root)).isFalse();
    }
}
