package io.goalmanager;

import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.parallel.Execution;
import org.junit.jupiter.api.parallel.ExecutionMode;
import org.w3c.dom.Document;
import org.w3c.dom.Element;
import org.w3c.dom.NodeList;

import javax.xml.parsers.DocumentBuilderFactory;
import java.io.File;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import java.util.zip.ZipEntry;
import java.util.zip.ZipFile;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * The library as a user gets it: this project is built and installed (with Maven, into a local
 * repository of its own under {@code target/library-it}, seeded from the usual one), then a
 * throwaway copy of the example project of {@code docs/testing.md} ({@code src/it/example-project},
 * plus a Java test and an ASL test that fail on purpose) is built against the installed artifact
 * alone. Its class path must hold no class twice, its tests must pass and fail as written, and the
 * failures must show the goal's context tree. Skipped when Maven is not on the PATH.
 *
 * <p>It runs beside the rest of the suite (see {@code junit-platform.properties}): it mostly waits
 * for the two child builds.
 */
@Execution(ExecutionMode.CONCURRENT)
class LibraryArtifactTest {
    private static final Path ROOT = Path.of("").toAbsolutePath();
    private static final Path WORK = ROOT.resolve("target/library-it");
    private static final Path REPO = WORK.resolve("repo");
    private static final String VERSION = System.getProperty("goalmanager.version", "0.1.0");
    private static final long BUILD_MINUTES = 6;

    private static Path project;
    private static Path example;

    @BeforeAll
    static void installAndBuildTheExample() throws Exception {
        Assumptions.assumeTrue(mavenOnPath(), "Maven (mvn) is not on the PATH: the install test of the library is skipped");
        Files.createDirectories(WORK);
        Path settings = WORK.resolve("seed-settings.xml");
        Files.writeString(settings, seedSettings());

        // this project, as a fresh checkout has it (sources and pom, no build output)
        project = WORK.resolve("goal-manager");
        deleteTree(project);
        Files.createDirectories(project);
        Files.copy(ROOT.resolve("pom.xml"), project.resolve("pom.xml"));
        copyTree(ROOT.resolve("src/main"), project.resolve("src/main"));
        maven(project, settings, "install.log", "-DskipTests", "install");

        example = WORK.resolve("example");
        deleteTree(example);
        copyTree(ROOT.resolve("src/it/example-project"), example);
        Files.writeString(example.resolve("src/test/java/com/example/robot/FailsOnPurposeTest.java"), FAILING_JAVA_TEST);
        Files.writeString(example.resolve("src/test/resources/robot-tests/fails_on_purpose_test.asl"), FAILING_ASL_TEST);
        maven(example, settings, "example.log", "-Dmaven.test.failure.ignore=true",
                "org.apache.maven.plugins:maven-dependency-plugin:3.6.1:build-classpath",
                "-Dmdep.outputFile=" + example.resolve("classpath.txt"), "-Dmdep.includeScope=test",
                "-DargLine=-XX:TieredStopAtLevel=1 -XX:+UseSerialGC", "test");
    }

    @Test
    void theInstalledArtifactsAreTheLibraryItsSourcesItsJavadocAndTheCommandLinesJar() throws IOException {
        Path dir = REPO.resolve("io/goalmanager/goal-manager/" + VERSION);
        String base = "goal-manager-" + VERSION;
        for (String suffix : List.of(".pom", ".jar", "-sources.jar", "-javadoc.jar", "-all.jar")) {
            assertThat(dir.resolve(base + suffix)).as(base + suffix).isRegularFile();
        }
        List<String> library = entries(dir.resolve(base + ".jar"));
        assertThat(library).filteredOn(e -> e.endsWith(".class")).isNotEmpty().allMatch(e -> e.startsWith("io/goalmanager/"));
        assertThat(library).doesNotContain("log4j2.xml");
        assertThat(library).contains("io/goalmanager/testing/GoalManagerExtension.class", "io/goalmanager/GoalManager.class");
        // the benchmarks are test sources: bin/bench runs them, no jar ships them
        assertThat(library).noneMatch(e -> e.startsWith("io/goalmanager/bench/"));
        assertThat(entries(dir.resolve(base + "-sources.jar"))).contains("io/goalmanager/GoalManager.java",
                "io/goalmanager/testing/TestGoalManager.java");
        assertThat(entries(dir.resolve(base + "-javadoc.jar"))).contains("io/goalmanager/testing/GoalAssertions.html",
                "io/goalmanager/GoalManager.html");
        List<String> all = entries(dir.resolve(base + "-all.jar"));
        assertThat(all).contains("log4j2.xml", "io/goalmanager/cli/Main.class", "picocli/CommandLine.class",
                "org/apache/logging/log4j/core/Logger.class", "fr/uga/pddl4j/parser/Parser.class",
                "org/fife/ui/rsyntaxtextarea/RSyntaxTextArea.class");
        assertThat(all).noneMatch(e -> e.startsWith("org/junit/") || e.startsWith("org/hamcrest/")
                || e.startsWith("io/goalmanager/bench/"));
    }

    @Test
    void theInstalledPomDeclaresTheFeaturesLibrariesAsOptional() throws Exception {
        Document pom = DocumentBuilderFactory.newInstance().newDocumentBuilder()
                .parse(REPO.resolve("io/goalmanager/goal-manager/" + VERSION + "/goal-manager-" + VERSION + ".pom").toFile());
        Map<String, String> scopes = new HashMap<>();
        NodeList deps = pom.getElementsByTagName("dependency");
        for (int i = 0; i < deps.getLength(); i++) {
            Element d = (Element) deps.item(i);
            if (d.getParentNode().getParentNode().getNodeName().equals("dependencyManagement")) {
                continue;
            }
            String optional = text(d, "optional");
            String scope = text(d, "scope");
            scopes.put(text(d, "artifactId"), (scope == null ? "compile" : scope) + ("true".equals(optional) ? " optional" : ""));
        }
        assertThat(scopes).containsEntry("log4j-api", "compile")
                .containsEntry("antlr4-runtime", "compile")
                .containsEntry("tuprolog", "compile")
                .containsEntry("log4j-core", "runtime optional")
                .containsEntry("rsyntaxtextarea", "compile optional")
                .containsEntry("pddl4j", "compile optional")
                .containsEntry("junit-jupiter-api", "compile optional");
    }

    @Test
    void theExampleDependsOnTheInstalledLibraryAloneAndHasNoClassTwice() throws IOException {
        List<Path> classPath = new ArrayList<>();
        for (String e : Files.readString(example.resolve("classpath.txt")).trim().split(File.pathSeparator)) {
            classPath.add(Path.of(e));
        }
        assertThat(classPath).anyMatch(p -> p.equals(REPO.resolve("io/goalmanager/goal-manager/" + VERSION
                + "/goal-manager-" + VERSION + ".jar")));
        assertThat(classPath).allMatch(p -> p.startsWith(REPO), "every entry from the example's own repository");
        assertThat(classPath).noneMatch(p -> p.getFileName().toString().contains("pddl4j")
                || p.getFileName().toString().contains("rsyntaxtextarea") || p.getFileName().toString().endsWith("-all.jar"));
        classPath.add(example.resolve("target/classes"));
        classPath.add(example.resolve("target/test-classes"));

        Map<String, List<String>> where = new HashMap<>();
        for (Path p : classPath) {
            for (String c : classes(p)) {
                where.computeIfAbsent(c, k -> new ArrayList<>()).add(p.getFileName().toString());
            }
        }
        assertThat(where).hasSizeGreaterThan(1000);
        List<String> twice = where.entrySet().stream().filter(e -> e.getValue().size() > 1)
                .map(e -> e.getKey() + " in " + e.getValue()).sorted().toList();
        assertThat(twice).as("classes found twice on the example's test class path").isEmpty();
    }

    @Test
    void theExamplesTestsPassAndTheOnesWrittenToFailFailWithTheContextTree() throws Exception {
        Map<String, Report> reports = reports(example.resolve("target/surefire-reports"));

        assertThat(reports.keySet()).containsExactlyInAnyOrder(
                "KitchenTest.fetchesTheMug", "KitchenTest.cannotFetchWhatIsNotOnTheTable",
                "KitchenTest.aSlipperyGlassStaysOnTheTable",
                "KitchenScriptsTest.testTidyUpEmptiesTheTable (the mug and the plate end up in the gripper)",
                "KitchenScriptsTest.testTheGlassSlips",
                "KitchenScriptsTest.testTheCupIsFetched",
                "FailsOnPurposeTest.theGlassIsFetched");
        for (Map.Entry<String, Report> e : reports.entrySet()) {
            boolean shouldFail = e.getKey().startsWith("FailsOnPurposeTest") || e.getKey().endsWith("testTheCupIsFetched");
            assertThat(e.getValue().failure() != null).as(e.getKey() + ": " + e.getValue()).isEqualTo(shouldFail);
        }
        assertThat(reports.get("FailsOnPurposeTest.theGlassIsFetched").failure())
                .startsWith("expected goal 1 fetch(self,glass) to succeed, but it FAILED with FAIL and the fail condition "
                        + "exception(\"java.lang.IllegalStateException\",\"glass slipped\")")
                .contains("context tree:\n  goal fetch(self,glass)  FAIL")
                .contains("\n      grasp(self,glass)  FAIL  exception(\"java.lang.IllegalStateException\",\"glass slipped\")"
                        + "  {?thing=glass}  ")
                .contains("op:log lines of goal 1:\n  INFO  reaching for glass\n");
        assertThat(reports.get("KitchenScriptsTest.testTheCupIsFetched").failure())
                .containsPattern("^\\[\\S+fails_on_purpose_test\\.asl:2:1 testTheCupIsFetched\\] expected goal 1 "
                        + "testTheCupIsFetched\\(self\\) to succeed, but it FAILED with FAIL_PRECONDITIONS and the fail "
                        + "condition not\\(on\\(table,cup\\)\\)")
                .contains("\n    testTheCupIsFetched(self)  FAIL_PRECONDITIONS  not(on(table,cup))")
                .contains("\n      fetch(self,cup)  FAIL_PRECONDITIONS  not(on(table,cup))  {?thing=cup}");
    }

    @Test
    void theExamplesPomUsesThisVersion() throws IOException {
        assertThat(Files.readString(ROOT.resolve("src/it/example-project/pom.xml")))
                .contains("<artifactId>goal-manager</artifactId>\n      <version>" + VERSION + "</version>");
    }

    // ------------------------------------------------------------------ the throwaway tests

    private static final String FAILING_JAVA_TEST = """
            package com.example.robot;

            import io.goalmanager.testing.GoalManagerExtension;
            import io.goalmanager.testing.TestGoalManager;
            import org.junit.jupiter.api.Test;
            import org.junit.jupiter.api.extension.RegisterExtension;

            import static io.goalmanager.testing.GoalAssertions.assertThat;

            class FailsOnPurposeTest {
                @RegisterExtension
                final GoalManagerExtension gm = new GoalManagerExtension(TestGoalManager.builder()
                        .scriptResource("robot/kitchen.asl")
                        .fact("on(table,glass)")
                        .component(() -> new Gripper("glass")));

                @Test
                void theGlassIsFetched() {
                    assertThat(gm.run("fetch(self,glass)")).succeeded();
                }
            }
            """;

    private static final String FAILING_ASL_TEST = """
            // fails on purpose: there is no cup on the table
            () = testTheCupIsFetched() {
                act:fetch(cup);
            }
            """;

    // ------------------------------------------------------------------ helpers

    private static boolean mavenOnPath() {
        String path = System.getenv("PATH");
        if (path == null) {
            return false;
        }
        for (String d : path.split(File.pathSeparator)) {
            if (Files.isExecutable(Path.of(d, "mvn"))) {
                return true;
            }
        }
        return false;
    }

    /** A repository that serves what the usual local repository has; the rest comes from the usual remote ones. */
    private static String seedSettings() {
        String local = System.getProperty("goalmanager.localRepository");
        Path seed = local != null && !local.isBlank() ? Path.of(local)
                : Path.of(System.getProperty("user.home"), ".m2", "repository");
        String url = seed.toUri().toString();
        return """
                <settings>
                  <profiles>
                    <profile>
                      <id>seed</id>
                      <repositories>
                        <repository><id>seed</id><url>%1$s</url>
                          <releases><checksumPolicy>ignore</checksumPolicy></releases>
                          <snapshots><enabled>false</enabled></snapshots></repository>
                      </repositories>
                      <pluginRepositories>
                        <pluginRepository><id>seed</id><url>%1$s</url>
                          <releases><checksumPolicy>ignore</checksumPolicy></releases>
                          <snapshots><enabled>false</enabled></snapshots></pluginRepository>
                      </pluginRepositories>
                    </profile>
                  </profiles>
                  <activeProfiles><activeProfile>seed</activeProfile></activeProfiles>
                </settings>
                """.formatted(url);
    }

    private static void maven(Path dir, Path settings, String log, String... args) throws Exception {
        List<String> cmd = new ArrayList<>(List.of("mvn", "-B", "-ntp", "-gs", settings.toString(),
                "-Dmaven.repo.local=" + REPO));
        cmd.addAll(List.of(args));
        Path out = WORK.resolve(log);
        ProcessBuilder pb = new ProcessBuilder(cmd).directory(dir.toFile()).redirectErrorStream(true)
                .redirectOutput(out.toFile()).redirectInput(ProcessBuilder.Redirect.from(new File("/dev/null")));
        // short builds: a quick start beats a fully optimising JIT
        pb.environment().put("MAVEN_OPTS", "-XX:TieredStopAtLevel=1 -XX:+UseSerialGC");
        Process p = pb.start();
        if (!p.waitFor(BUILD_MINUTES, TimeUnit.MINUTES)) {
            p.descendants().forEach(ProcessHandle::destroyForcibly);
            p.destroyForcibly();
            throw new AssertionError(String.join(" ", cmd) + " did not end within " + BUILD_MINUTES + " minutes; see " + out);
        }
        if (p.exitValue() != 0) {
            List<String> lines = Files.readAllLines(out);
            throw new AssertionError(String.join(" ", cmd) + " in " + dir + " failed (" + out + "):\n"
                    + String.join("\n", lines.subList(Math.max(0, lines.size() - 40), lines.size())));
        }
    }

    /** One test case of a Surefire report: its failure message, or null when it passed. */
    private record Report(String failure) {
    }

    private static Map<String, Report> reports(Path dir) throws Exception {
        Map<String, Report> out = new HashMap<>();
        try (Stream<Path> files = Files.list(dir)) {
            for (Path f : files.filter(f -> f.getFileName().toString().startsWith("TEST-")).toList()) {
                Document d = DocumentBuilderFactory.newInstance().newDocumentBuilder().parse(f.toFile());
                NodeList cases = d.getElementsByTagName("testcase");
                for (int i = 0; i < cases.getLength(); i++) {
                    Element c = (Element) cases.item(i);
                    String cls = c.getAttribute("classname");
                    String name = cls.substring(cls.lastIndexOf('.') + 1) + "." + c.getAttribute("name").replaceAll("\\(\\)$", "");
                    String failure = null;
                    for (String tag : List.of("failure", "error")) {
                        NodeList f2 = c.getElementsByTagName(tag);
                        if (f2.getLength() > 0) {
                            failure = ((Element) f2.item(0)).getAttribute("message");
                        }
                    }
                    out.put(name, new Report(failure));
                }
            }
        }
        return out;
    }

    private static String text(Element parent, String tag) {
        NodeList l = parent.getElementsByTagName(tag);
        return l.getLength() == 0 ? null : l.item(0).getTextContent().trim();
    }

    private static List<String> entries(Path jar) throws IOException {
        try (ZipFile z = new ZipFile(jar.toFile())) {
            return z.stream().map(ZipEntry::getName).toList();
        }
    }

    /** The class files of a jar or folder, by name; multi-release versions and module descriptors left out. */
    private static List<String> classes(Path p) throws IOException {
        if (Files.isDirectory(p)) {
            try (Stream<Path> s = Files.walk(p)) {
                return s.filter(f -> f.toString().endsWith(".class")).map(f -> p.relativize(f).toString()).toList();
            }
        }
        return entries(p).stream().filter(e -> e.endsWith(".class")).filter(e -> !e.startsWith("META-INF/"))
                .filter(e -> !e.endsWith("module-info.class")).toList();
    }

    private static void copyTree(Path from, Path to) throws IOException {
        try (Stream<Path> s = Files.walk(from)) {
            for (Path f : (Iterable<Path>) s::iterator) {
                Path target = to.resolve(from.relativize(f).toString());
                if (Files.isDirectory(f)) {
                    Files.createDirectories(target);
                } else {
                    Files.copy(f, target);
                }
            }
        }
    }

    private static void deleteTree(Path dir) throws IOException {
        if (!Files.exists(dir)) {
            return;
        }
        try (Stream<Path> s = Files.walk(dir)) {
            s.sorted(Comparator.reverseOrder()).forEach(f -> {
                try {
                    Files.delete(f);
                } catch (IOException e) {
                    throw new UncheckedIOException(e);
                }
            });
        }
    }
}
