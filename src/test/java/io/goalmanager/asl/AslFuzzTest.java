package io.goalmanager.asl;

import io.goalmanager.operators.StandardOperators;
import org.junit.jupiter.api.Test;

import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import static io.goalmanager.asl.AslTestSupport.CONFORMANCE;
import static io.goalmanager.asl.AslTestSupport.RESOURCES;
import static io.goalmanager.asl.AslTestSupport.aslFiles;
import static io.goalmanager.asl.AslTestSupport.read;
import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.fail;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;

/**
 * Mutated scripts never break the loader: it always returns, in bounded time, either definitions
 * without errors (which the writer can then write back) or errors with real positions.
 */
class AslFuzzTest {
    private static final long SEED = 0x5EEDA51L;
    private static final int MUTANTS = 5000;
    private static final Duration PER_INPUT = Duration.ofSeconds(5);
    private static final String PUNCTUATION = "(){}[];:,.=!?~&|+-*/%<>\"'#@\\$^`";
    private static final String[] WORDS = {"if", "else", "elseif", "catch", "try", "finally", "async", "join", "exit",
            "return", "for", "foreach", "while", "do", "conditions", "effects", "or", "pre", "obs", "infer", "act:",
            "op:", "goal:", "tsc:", "?x", "!y", "\"", "/*", "*/", "//", "\n", "1e999", "-", "0.5f", "X", "()", "{}", "{", "}"};
    private static final Pattern TOKEN = Pattern.compile("\\s+|\\w+|\"(\\\\.|[^\"\\\\])*\"|.");

    @Test
    void mutatedScriptsGiveDefinitionsOrPositionedErrors() {
        List<String> seeds = new ArrayList<>();
        for (Path p : aslFiles(CONFORMANCE)) {
            seeds.add(read(p));
        }
        for (Path p : aslFiles(RESOURCES)) {
            seeds.add(read(p));
        }
        assertThat(seeds).hasSizeGreaterThanOrEqualTo(7);
        AslLoader loader = new AslLoader(null, StandardOperators.database()::has);
        Random rnd = new Random(SEED);
        int loaded = 0;
        for (int i = 0; i < MUTANTS; i++) {
            String text = mutate(seeds.get(rnd.nextInt(seeds.size())), rnd);
            int n = i;
            LoadResult r = assertTimeoutPreemptively(PER_INPUT, () -> loader.load(text, "fuzz.asl"),
                    () -> "mutant " + n + " took too long:\n" + text);
            check(r, text, n);
            if (r.ok()) {
                loaded++;
            }
        }
        // the mutations must also leave some files loadable, or the round-trip check never runs
        assertThat(loaded).isGreaterThan(MUTANTS / 50);
    }

    @Test
    void deepNestingIsAnErrorNotACrash() {
        int depth = 200_000;
        String conds = "(".repeat(depth) + "true" + ")".repeat(depth);
        String terms = "p(".repeat(depth) + "x" + ")".repeat(depth);
        String blocks = "if (true) {".repeat(depth) + "}".repeat(depth);
        AslLoader loader = new AslLoader();
        for (String body : List.of("if (" + conds + ") { }", "!t = " + terms + ";", blocks)) {
            LoadResult r = assertTimeoutPreemptively(Duration.ofSeconds(30),
                    () -> loader.load("() = deep() {\n" + body + "\n}\n", "deep.asl"));
            assertThat(r.ok()).isFalse();
            assertThat(r.definitions()).isEmpty();
            assertThat(r.errors()).extracting(AslProblem::toString)
                    .contains("deep.asl:1:1: the script nests too deeply to be loaded (parentheses, braces or terms inside each other)");
        }
    }

    private static void check(LoadResult r, String text, int n) {
        assertThat(r).as("mutant %d", n).isNotNull();
        int lines = 1 + (int) text.chars().filter(c -> c == '\n').count();
        for (AslProblem p : r.problems()) {
            if (p.line() < 1 || p.column() < 1 || p.line() > lines || p.message().isBlank() || !p.source().equals("fuzz.asl")) {
                fail("mutant " + n + ": badly placed problem " + p + " in a file of " + lines + " lines:\n" + text);
            }
        }
        if (!r.ok()) {
            assertThat(r.definitions()).as("mutant %d has errors but definitions", n).isEmpty();
            return;
        }
        // whatever loads can be written back and loads to the same definitions
        String written;
        try {
            written = AslWriter.writeFile(r.definitions());
        } catch (RuntimeException e) {
            throw new AssertionError("mutant " + n + " loads but cannot be written:\n" + text, e);
        }
        LoadResult again = new AslLoader().load(written, "written.asl");
        assertThat(again.errors()).as("mutant %d written:\n%s\nfrom:\n%s", n, written, text).isEmpty();
        assertThat(again.definitions()).as("mutant %d written:\n%s\nfrom:\n%s", n, written, text).isEqualTo(r.definitions());
    }

    /** One to three random edits: characters, tokens, punctuation, keywords, duplication, truncation. */
    static String mutate(String s, Random rnd) {
        int edits = 1 + rnd.nextInt(3);
        for (int e = 0; e < edits && !s.isEmpty(); e++) {
            int at = rnd.nextInt(s.length());
            switch (rnd.nextInt(9)) {
                case 0: // delete a character
                    s = s.substring(0, at) + s.substring(at + 1);
                    break;
                case 1: // duplicate a short range
                    int end = Math.min(s.length(), at + 1 + rnd.nextInt(12));
                    s = s.substring(0, end) + s.substring(at, end) + s.substring(end);
                    break;
                case 2: // insert punctuation
                    s = s.substring(0, at) + PUNCTUATION.charAt(rnd.nextInt(PUNCTUATION.length())) + s.substring(at);
                    break;
                case 3: // insert a keyword or fragment
                    s = s.substring(0, at) + WORDS[rnd.nextInt(WORDS.length)] + s.substring(at);
                    break;
                case 4: // truncate
                    s = s.substring(0, at);
                    break;
                case 5: // replace a character by a random printable one
                    s = s.substring(0, at) + (char) (32 + rnd.nextInt(95)) + s.substring(at + 1);
                    break;
                default: // token edits: delete, duplicate or swap tokens
                    s = tokenEdit(s, rnd);
                    break;
            }
        }
        return s;
    }

    private static String tokenEdit(String s, Random rnd) {
        List<String> tokens = new ArrayList<>();
        Matcher m = TOKEN.matcher(s);
        while (m.find()) {
            tokens.add(m.group());
        }
        if (tokens.size() < 2) {
            return s;
        }
        int i = rnd.nextInt(tokens.size() - 1);
        switch (rnd.nextInt(3)) {
            case 0:
                tokens.remove(i);
                break;
            case 1:
                tokens.add(i, tokens.get(i));
                break;
            default:
                String t = tokens.get(i);
                int j = Math.min(tokens.size() - 1, i + 1 + rnd.nextInt(3));
                tokens.set(i, tokens.get(j));
                tokens.set(j, t);
                break;
        }
        return String.join("", tokens);
    }
}
