package io.goalmanager.docs;

import io.goalmanager.annotations.Action;
import io.goalmanager.fol.Symbol;
import io.goalmanager.testing.GoalAssertions;
import io.goalmanager.testing.TestGoalManager;
import org.junit.jupiter.api.Test;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.catchThrowableOfType;

/**
 * The code of docs/testing.md and docs/embedding.md is the code that the tests build and run.
 * Before a fenced block, {@code <!-- snippet: FILE -->} says that the block is that whole file and
 * {@code <!-- snippet: FILE#NAME -->} that it is the region between the lines holding
 * {@code docs:begin NAME} and {@code docs:end NAME} (without its common indentation);
 * {@code <!-- versions-of: pom.xml -->} that every dependency in the block has the version that pom
 * gives it; {@code <!-- output: kitchen-glass -->} that the block is what a test here prints.
 * A java, xml, asl or prolog block with none of these is an error: it could rot unseen.
 */
class DocSnippetsTest {
    private static final List<Path> PAGES = List.of(Path.of("docs/testing.md"), Path.of("docs/embedding.md"));
    private static final Set<String> CHECKED_LANGUAGES = Set.of("java", "xml", "asl", "prolog");
    private static final Pattern MARKER = Pattern.compile("<!-- (snippet|versions-of|output): (\\S+) -->");

    /** A fenced block and the marker line before it (or null). */
    record Block(Path page, int line, String language, String marker, String text) {
    }

    @Test
    void everyCodeBlockIsCheckedAgainstTheFilesTheTestsUse() throws IOException {
        List<String> problems = new ArrayList<>();
        int checked = 0;
        for (Path page : PAGES) {
            for (Block b : blocks(page)) {
                String where = b.page() + ":" + b.line();
                if (b.marker() == null) {
                    if (CHECKED_LANGUAGES.contains(b.language())) {
                        problems.add(where + ": a " + b.language() + " block without a snippet marker");
                    }
                    continue;
                }
                Matcher m = MARKER.matcher(b.marker());
                if (!m.matches()) {
                    problems.add(where + ": not a marker: " + b.marker());
                    continue;
                }
                checked++;
                switch (m.group(1)) {
                    case "snippet" -> {
                        String want = snippet(m.group(2));
                        if (!want.equals(b.text())) {
                            problems.add(where + ": the block differs from " + m.group(2) + "; it should read:\n" + want);
                        }
                    }
                    case "versions-of" -> problems.addAll(versions(where, b.text(), Path.of(m.group(2))));
                    case "output" -> {
                        String want = normalise(output(m.group(2)));
                        if (!want.equals(normalise(b.text()))) {
                            problems.add(where + ": the output differs; it should read:\n" + want);
                        }
                    }
                    default -> problems.add(where + ": unknown marker " + m.group(1));
                }
            }
        }
        assertThat(problems).as(String.join("\n\n", problems)).isEmpty();
        assertThat(checked).isGreaterThan(10);
    }

    // ------------------------------------------------------------------ parsing the pages

    static List<Block> blocks(Path page) throws IOException {
        List<String> lines = Files.readAllLines(page);
        List<Block> out = new ArrayList<>();
        for (int i = 0; i < lines.size(); i++) {
            String l = lines.get(i);
            if (!l.startsWith("```")) {
                continue;
            }
            String lang = l.substring(3).trim();
            String marker = i > 0 && lines.get(i - 1).startsWith("<!-- ") ? lines.get(i - 1).trim() : null;
            int start = i + 1;
            int end = start;
            while (end < lines.size() && !lines.get(end).startsWith("```")) {
                end++;
            }
            out.add(new Block(page, i + 1, lang, marker, String.join("\n", lines.subList(start, end)) + "\n"));
            i = end;
        }
        return out;
    }

    /** A whole file, or a named region of it without its common indentation. */
    static String snippet(String ref) throws IOException {
        int hash = ref.indexOf('#');
        Path file = Path.of(hash < 0 ? ref : ref.substring(0, hash));
        String text = Files.readString(file);
        if (hash < 0) {
            return text;
        }
        String name = ref.substring(hash + 1);
        List<String> region = new ArrayList<>();
        boolean in = false;
        for (String l : text.split("\n", -1)) {
            if (l.contains("docs:begin " + name) && l.trim().endsWith(name) || l.contains("docs:begin " + name + " ")) {
                in = true;
                continue;
            }
            if (in && l.contains("docs:end " + name)) {
                in = false;
                break;
            }
            if (in) {
                region.add(l);
            }
        }
        if (region.isEmpty()) {
            throw new AssertionError("no region " + name + " in " + file);
        }
        int indent = region.stream().filter(l -> !l.isBlank()).mapToInt(l -> l.length() - l.stripLeading().length())
                .min().orElse(0);
        StringBuilder sb = new StringBuilder();
        for (String l : region) {
            sb.append(l.isBlank() ? "" : l.substring(indent)).append('\n');
        }
        return sb.toString();
    }

    private static final Pattern DEPENDENCY = Pattern.compile(
            "<groupId>([^<]+)</groupId>\\s*<artifactId>([^<]+)</artifactId>\\s*<version>([^<]+)</version>");

    /** Every dependency of the block with the version the pom gives it (properties resolved). */
    static List<String> versions(String where, String block, Path pom) throws IOException {
        String p = Files.readString(pom);
        Map<String, String> props = new HashMap<>();
        Matcher pm = Pattern.compile("<([a-zA-Z0-9.]+)>([^<$]+)</\\1>").matcher(p.substring(p.indexOf("<properties>"),
                p.indexOf("</properties>")));
        while (pm.find()) {
            props.put(pm.group(1), pm.group(2));
        }
        props.put("project.version", "0.1.0");
        Map<String, String> declared = new HashMap<>();
        Matcher dm = DEPENDENCY.matcher(p);
        while (dm.find()) {
            String v = dm.group(3);
            Matcher ref = Pattern.compile("\\$\\{([^}]+)}").matcher(v);
            if (ref.matches()) {
                v = props.getOrDefault(ref.group(1), v);
            }
            declared.put(dm.group(1) + ":" + dm.group(2), v);
        }
        String own = Pattern.compile("<artifactId>goal-manager</artifactId>\\s*<version>([^<]+)</version>").matcher(p)
                .results().map(r -> r.group(1)).findFirst().orElse("?");
        declared.put("io.goalmanager:goal-manager", own);
        List<String> problems = new ArrayList<>();
        Matcher bm = DEPENDENCY.matcher(block);
        int n = 0;
        while (bm.find()) {
            n++;
            String key = bm.group(1) + ":" + bm.group(2);
            String want = declared.get(key);
            if (want == null) {
                problems.add(where + ": " + key + " is not a dependency of " + pom);
            } else if (!want.equals(bm.group(3))) {
                problems.add(where + ": " + key + " is " + bm.group(3) + " here but " + want + " in " + pom);
            }
        }
        if (n == 0) {
            problems.add(where + ": no dependency in the block");
        }
        return problems;
    }

    // ------------------------------------------------------------------ outputs

    /** The example project's gripper, as docs/testing.md shows it. */
    public static class Gripper {
        @Action
        public void grasp(Symbol thing) {
            if (thing.getName().equals("glass")) {
                throw new IllegalStateException(thing + " slipped");
            }
        }
    }

    static String output(String name) {
        if (!name.equals("kitchen-glass")) {
            throw new AssertionError("no output " + name);
        }
        try (TestGoalManager gm = TestGoalManager.builder()
                .script(Path.of("src/it/example-project/src/main/resources/robot/kitchen.asl"))
                .fact("on(table,glass)")
                .component(new Gripper())
                .build()) {
            AssertionError e = catchThrowableOfType(AssertionError.class,
                    () -> GoalAssertions.assertThat(gm.run("fetch(self,glass)")).succeeded());
            return e.getMessage();
        }
    }

    /** Durations vary from run to run. */
    static String normalise(String text) {
        return text.replaceAll("\\d+ ms", "N ms").strip() + "\n";
    }
}
