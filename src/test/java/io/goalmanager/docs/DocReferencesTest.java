package io.goalmanager.docs;

import org.junit.jupiter.api.Test;

import java.io.IOException;
import java.nio.charset.MalformedInputException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * The project's normative text is {@code docs/} (above all {@code docs/semantics.md}): comments, tests
 * and pages cite it and nothing outside the repository, which someone who clones the project could
 * not follow. Every link into a page must name an anchor that page has.
 */
class DocReferencesTest {
    private static final List<Path> SCANNED = List.of(Path.of("src"), Path.of("docs"), Path.of("README.md"));

    private static final Path SELF = Path.of("src/test/java/io/goalmanager/docs/DocReferencesTest.java");

    /**
     * Citations of specification files that live outside the repository (this file is not scanned:
     * it names them). A random seed ({@code new Random(seed)}) is not a citation.
     */
    private static final List<Pattern> EXTERNAL = List.of(
            Pattern.compile("SPEC\\.md|DESIGN\\.md", Pattern.CASE_INSENSITIVE),
            Pattern.compile("seeds/0"),
            Pattern.compile("\\bseed(?:'s)?\\s+(?:section|documentation|doc\\b|\\d)", Pattern.CASE_INSENSITIVE),
            Pattern.compile("\\(seed[\\s:;,]|\\bthe seed\\b|\\bseed's\\b", Pattern.CASE_INSENSITIVE),
            Pattern.compile("\u00a7"));

    /** {@code page.md#anchor} in a Markdown link or a comment; {@code #more} after it on the same line. */
    private static final Pattern LINK = Pattern.compile("(?:docs/)?([a-z]+)\\.md#([a-z0-9-]+)((?:\\}?,\\s*(?:\\{@code\\s*)?#[a-z0-9-]+)*)");
    private static final Pattern MORE = Pattern.compile("#([a-z0-9-]+)");
    private static final Pattern LOCAL = Pattern.compile("\\]\\(#([a-z0-9-]+)\\)");
    private static final Pattern HEADING = Pattern.compile("^#{1,6}\\s+(.*?)\\s*$");
    private static final Pattern EXPLICIT = Pattern.compile("<a id=\"([^\"]+)\"></a>");

    @Test
    void nothingCitesASpecificationOutsideTheRepository() throws IOException {
        List<String> hits = new ArrayList<>();
        for (Path file : textFiles()) {
            if (file.equals(SELF)) {
                continue;
            }
            List<String> lines = lines(file);
            for (int i = 0; i < lines.size(); i++) {
                for (Pattern p : EXTERNAL) {
                    if (p.matcher(lines.get(i)).find()) {
                        hits.add(file + ":" + (i + 1) + ": " + lines.get(i).strip());
                    }
                }
            }
        }
        assertThat(hits).as("cite a docs/ page instead (docs/semantics.md for behaviour):\n"
                + String.join("\n", hits)).isEmpty();
    }

    @Test
    void theScanWouldSeeACitation() {
        assertThat(EXTERNAL.stream().filter(p -> p.matcher("as SPEC" + ".md section 4 says").find())).hasSize(1);
        assertThat(EXTERNAL.stream().filter(p -> p.matcher("(seed section 2.6.3)").find())).isNotEmpty();
        assertThat(EXTERNAL.stream().filter(p -> p.matcher("(seed 3.1.2)").find())).isNotEmpty();
        assertThat(EXTERNAL.stream().filter(p -> p.matcher("(seed: \"when interfaced with a planner\")").find())).isNotEmpty();
        assertThat(EXTERNAL.stream().filter(p -> p.matcher("Random rnd = new Random(seed);").find())).isEmpty();
        assertThat(EXTERNAL.stream().filter(p -> p.matcher("long seed = Long.getLong(\"fuzz.seed\", 1L);").find())).isEmpty();
        assertThat(EXTERNAL.stream().filter(p -> p.matcher("List<String> seeds = new ArrayList<>();").find())).isEmpty();
    }

    @Test
    void everyLinkIntoAPageNamesOneOfItsAnchors() throws IOException {
        Map<String, Set<String>> anchors = new HashMap<>();
        try (Stream<Path> pages = Files.list(Path.of("docs"))) {
            for (Path page : pages.filter(p -> p.toString().endsWith(".md")).toList()) {
                anchors.put(page.getFileName().toString().replace(".md", ""), anchors(page));
            }
        }
        assertThat(anchors.get("semantics")).contains("lifecycle", "truth", "failure", "goal-forms", "cli", "http");
        List<String> broken = new ArrayList<>();
        int links = 0;
        for (Path file : textFiles()) {
            List<String> lines = lines(file);
            for (int i = 0; i < lines.size(); i++) {
                String where = file + ":" + (i + 1) + ": ";
                Matcher m = LINK.matcher(lines.get(i));
                while (m.find()) {
                    Set<String> known = anchors.get(m.group(1));
                    if (known == null) {
                        continue; // a page outside docs/ (README.md) or another project's
                    }
                    List<String> named = new ArrayList<>(List.of(m.group(2)));
                    Matcher more = MORE.matcher(m.group(3));
                    while (more.find()) {
                        named.add(more.group(1));
                    }
                    for (String a : named) {
                        links++;
                        if (!known.contains(a)) {
                            broken.add(where + m.group(1) + ".md#" + a);
                        }
                    }
                }
                if (file.startsWith("docs") && file.toString().endsWith(".md")) {
                    Set<String> own = anchors.get(file.getFileName().toString().replace(".md", ""));
                    Matcher local = LOCAL.matcher(lines.get(i));
                    while (local.find()) {
                        links++;
                        if (!own.contains(local.group(1))) {
                            broken.add(where + "#" + local.group(1));
                        }
                    }
                }
            }
        }
        assertThat(broken).as("links to anchors that do not exist:\n" + String.join("\n", broken)).isEmpty();
        assertThat(links).isGreaterThan(50);
    }

    @Test
    void headingsGetTheAnchorsGitHubGivesThem() {
        assertThat(slug("## 1. Command line".replaceFirst("^#+\\s+", ""))).isEqualTo("1-command-line");
        assertThat(slug("`POST /goals`: submit a goal")).isEqualTo("post-goals-submit-a-goal");
        assertThat(slug("Cancel, suspend, resume")).isEqualTo("cancel-suspend-resume");
    }

    /** The explicit anchors of a page and those GitHub derives from its headings. */
    private static Set<String> anchors(Path page) throws IOException {
        Set<String> out = new HashSet<>();
        Map<String, Integer> seen = new HashMap<>();
        boolean fenced = false;
        for (String line : lines(page)) {
            if (line.startsWith("```")) {
                fenced = !fenced;
                continue;
            }
            Matcher e = EXPLICIT.matcher(line);
            while (e.find()) {
                out.add(e.group(1));
            }
            Matcher h = HEADING.matcher(line);
            if (!fenced && h.matches()) {
                String s = slug(h.group(1));
                int n = seen.merge(s, 1, Integer::sum);
                out.add(n == 1 ? s : s + "-" + (n - 1));
            }
        }
        return out;
    }

    private static String slug(String heading) {
        return heading.toLowerCase().replaceAll("[^\\p{L}\\p{N} _-]", "").replace(' ', '-');
    }

    private static List<Path> textFiles() throws IOException {
        List<Path> out = new ArrayList<>();
        for (Path root : SCANNED) {
            try (Stream<Path> s = Files.walk(root)) {
                s.filter(Files::isRegularFile).forEach(out::add);
            }
        }
        return out;
    }

    /** The file's lines; none for a binary file (an image). */
    private static List<String> lines(Path file) throws IOException {
        try {
            return Files.readAllLines(file);
        } catch (MalformedInputException binary) {
            return List.of();
        }
    }
}
