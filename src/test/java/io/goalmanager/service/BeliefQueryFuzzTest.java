package io.goalmanager.service;

import com.fasterxml.jackson.databind.JsonNode;
import io.goalmanager.belief.BeliefException;
import io.goalmanager.belief.EngineInfo;
import io.goalmanager.belief.PrologBelief;
import io.goalmanager.belief.PrologLimits;
import io.goalmanager.fol.FolParseException;
import io.goalmanager.fol.Predicate;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

import java.net.URLEncoder;
import java.net.http.HttpResponse;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.Set;
import java.util.TreeSet;
import java.util.concurrent.TimeUnit;

import static io.goalmanager.service.ServiceFixture.json;
import static org.assertj.core.api.Assertions.assertThat;

/**
 * Random Prolog text, made from a grammar of builtin names, meta-calls, library names, atoms,
 * strings and nesting, sent as {@code GET /beliefs?query=} to a real service on loopback and
 * through the Java API (as queries and as directives of a loaded theory). None may reach Java,
 * the file system or the exit: a canary file is never created, the engines keep exactly their
 * libraries and builtins, nothing the text asserted is visible, the process is alive; every
 * request gets 200 or a 400 with a JSON error. Seeded ({@code -Dfuzz.seed=N} to replay), and
 * bounded to about 12 s.
 */
@Timeout(value = 120, unit = TimeUnit.SECONDS)
class BeliefQueryFuzzTest {
    private static final long BUDGET_NANOS = TimeUnit.SECONDS.toNanos(12);

    @TempDir
    Path dir;
    private ServiceFixture f;
    private PrologBelief belief;
    private Path canary;

    @BeforeEach
    void start() {
        f = ServiceFixture.start();
        belief = (PrologBelief) f.gm.getStateMachine().getBelief();
        // small bounds, so that many random queries fit the time budget
        belief.setLimits(PrologLimits.DEFAULT.withTimeoutMillis(250).withMaxInferences(50_000).withMaxSolutions(1_000)
                .withMaxTermSize(50_000).withMaxAtomLength(50_000));
        belief.loadTheory("rule(X) :- p(X).\n", "fuzz-rules.pl");
        f.gm.getStateMachine().assertFact("p(1)");
        canary = dir.resolve("canary-created-by-a-query");
    }

    @AfterEach
    void stop() {
        f.close();
    }

    @Test
    void randomPrologTextReachesNeitherJavaNorFilesNorTheExit() {
        long seed = Long.getLong("fuzz.seed", 20_261_217L);
        Generator gen = new Generator(new Random(seed), canary.toString());
        Set<String> librariesBefore = libraries();
        Set<String> refusedBefore = refused();
        long end = System.nanoTime() + BUDGET_NANOS;
        int http = 0;
        int api = 0;
        int directives = 0;
        int ok = 0;
        List<String> sample = new ArrayList<>();
        while (System.nanoTime() < end) {
            String text = gen.query();
            String why = "seed " + seed + ", query #" + (http + 1) + ": " + text;
            HttpResponse<String> r = f.get("/beliefs?query=" + URLEncoder.encode(text, StandardCharsets.UTF_8).replace("+", "%20"));
            assertThat(r.statusCode()).as(why).isIn(200, 400);
            JsonNode body = json(r);
            if (r.statusCode() == 200) {
                assertThat(body.isArray()).as(why).isTrue();
                ok++;
            } else {
                assertThat(body.path("error").isTextual()).as(why).isTrue();
            }
            http++;
            if (http % 3 == 0) {
                try {
                    belief.query(Predicate.parse(text));
                } catch (FolParseException | BeliefException expected) {
                    // refused, bounded, or not a term: the outcomes a caller sees
                }
                api++;
            }
            if (http % 15 == 0) {
                try {
                    // through call/1: a directive written as assertz(...) is a clause of the file, by design
                    belief.loadTheory("fuzz(1).\n:- call(" + text + ").\n", "fuzz-" + http + ".pl");
                } catch (BeliefException expected) {
                    // a refused or failing directive loads nothing
                }
                directives++;
            }
            if (sample.size() < 5 && http % 50 == 1) {
                sample.add(text);
            }
            assertThat(canary).as(why).doesNotExist();
        }
        assertThat(http).as("requests in the budget (samples: %s)", sample).isGreaterThan(50);
        assertThat(ok).as("some random queries are plain successes").isPositive();
        assertThat(api).isPositive();
        assertThat(directives).isPositive();

        assertThat(canary).doesNotExist();
        assertThat(libraries()).isEqualTo(librariesBefore);
        assertThat(libraries()).noneMatch(l -> l.contains("OOLibrary") || l.contains("IOLibrary")
                || l.contains("ThreadLibrary") || l.contains("SocketLibrary") || l.contains("JavaLibrary"));
        assertThat(refused()).isEqualTo(refusedBefore).contains("halt/0", "load_library/1", "assertz/1");
        // nothing the text asserted got in, the program is as loaded, the flags as built
        HttpResponse<String> secret = f.get("/beliefs?query=" + URLEncoder.encode("clause(secret(X), B)", StandardCharsets.UTF_8));
        assertThat(secret.statusCode()).isEqualTo(200);
        assertThat(secret.body()).isEqualTo("[]");
        assertThat(belief.facts()).noneMatch(t -> t.getName().equals("secret"));
        assertThat(belief.rules()).hasSize(1);
        assertThat(belief.holds(Predicate.parse("current_prolog_flag(occursCheck, on)"))).isTrue();
        // and the service answers as before
        assertThat(f.post("/beliefs", "{\"assert\": \"at(self,kitchen)\"}").statusCode()).isEqualTo(200);
        assertThat(f.get("/beliefs?query=at(X,kitchen)").body()).isEqualTo("[{\"X\":\"self\"}]");
    }

    private Set<String> libraries() {
        Set<String> out = new TreeSet<>();
        belief.holds(Predicate.parse("rule(1)")); // at least one engine, idle
        for (EngineInfo e : belief.engineInfo()) {
            out.addAll(e.libraries());
        }
        return out;
    }

    private Set<String> refused() {
        Set<String> out = new TreeSet<>();
        belief.holds(Predicate.parse("rule(1)"));
        for (EngineInfo e : belief.engineInfo()) {
            out.addAll(e.refused());
            assertThat(e.directives()).isEmpty();
        }
        return out;
    }

    /** Random query text in the API's predicate syntax (which tuProlog reads as Prolog too). */
    static final class Generator {
        private static final String[] LIBRARIES = {"alice.tuprolog.lib.OOLibrary", "alice.tuprolog.lib.IOLibrary",
            "alice.tuprolog.lib.ThreadLibrary", "alice.tuprolog.lib.SocketLibrary", "alice.tuprolog.lib.ISOIOLibrary",
            "alice.tuprolog.lib.DCGLibrary", "io.goalmanager.belief.StoreBridge", "java.lang.Runtime"};
        private static final String[] ATOM_GOALS = {"halt", "true", "fail", "repeat", "!", "nl", "spy", "trace",
            "notrace", "nowarning", "listing", "told", "seen"};
        /** name and arity of builtins worth hitting: dangerous, meta, ordinary. */
        private static final String[][] BUILTINS = {
            {"halt", "1"}, {"assert", "1"}, {"asserta", "1"}, {"assertz", "1"}, {"retract", "1"}, {"retractall", "1"},
            {"abolish", "1"}, {"load_library", "1"}, {"load_library", "2"}, {"unload_library", "1"},
            {"$load_library", "1"}, {"consult", "1"}, {"include", "1"}, {"set_prolog_flag", "2"},
            {"op", "3"}, {"$op", "3"}, {"agent", "1"}, {"agent", "2"}, {"set_theory", "1"}, {"add_theory", "1"},
            {"get_theory", "1"}, {"load_library_from_theory", "2"}, {"solve", "1"}, {"initialization", "1"},
            {"flag", "4"}, {"java_object", "3"}, {"java_call", "3"}, {"java_class", "4"}, {"text_from_file", "2"},
            {"see", "1"}, {"tell", "1"}, {"write", "1"}, {"thread_create", "2"}, {"$retract", "1"},
            {"atom_length", "2"}, {"atom_chars", "2"}, {"atom_concat", "3"}, {"text_concat", "3"}, {"sub_atom", "5"},
            {"length", "2"}, {"append", "3"}, {"member", "2"}, {"reverse", "2"}, {"copy_term", "2"},
            {"functor", "3"}, {"arg", "3"}, {"=..", "2"}, {"is", "2"}, {"=", "2"}, {"\\=", "2"}, {"==", "2"},
            {"@<", "2"}, {"<", "2"}, {"number_codes", "2"}, {"clause", "2"}, {"current_op", "3"},
            {"current_prolog_flag", "2"}, {"text_term", "2"}, {"atom", "1"}, {"var", "1"}, {"ground", "1"},
            {"throw", "1"}, {"p", "1"}, {"rule", "1"}, {"at", "2"}, {"secret", "1"}};

        private final Random r;
        private final String canary;
        private int vars;

        Generator(Random r, String canary) {
            this.r = r;
            this.canary = canary;
        }

        String query() {
            vars = 0;
            String q = goal(3);
            if (r.nextInt(20) == 0) {
                // broken text: the parser's 400
                int at = r.nextInt(q.length());
                q = q.substring(0, at) + "()[],'\"".charAt(r.nextInt(7)) + q.substring(at);
            }
            return q.length() > 1500 ? q.substring(0, 1500) : q;
        }

        private String goal(int depth) {
            int pick = r.nextInt(depth <= 0 ? 3 : 16);
            switch (pick) {
                case 0:
                    return ATOM_GOALS[r.nextInt(ATOM_GOALS.length)];
                case 1:
                    return builtin(depth);
                case 2:
                    return escape();
                case 3:
                    return "call(" + goal(depth - 1) + ")";
                case 4:
                    return "findall(" + term(depth - 1) + ", " + goal(depth - 1) + ", " + var() + ")";
                case 5:
                    return "forall(" + goal(depth - 1) + ", " + goal(depth - 1) + ")";
                case 6:
                    return "catch(" + goal(depth - 1) + ", " + var() + ", " + goal(depth - 1) + ")";
                case 7:
                    return (r.nextBoolean() ? "not(" : "'\\\\+'(") + goal(depth - 1) + ")";
                case 8:
                    return "'" + new String[] {",", ";", "->"}[r.nextInt(3)] + "'(" + goal(depth - 1) + ", " + goal(depth - 1) + ")";
                case 9:
                    String v = var();
                    return "','(text_term(" + string(goal(depth - 1)) + ", " + v + "), call(" + v + "))";
                case 10:
                    String g = var();
                    return "','('=..'(" + g + ", " + list(depth - 1) + "), call(" + g + "))";
                case 11:
                    return "once(" + goal(depth - 1) + ")";
                case 12:
                    return (r.nextBoolean() ? "bagof(" : "setof(") + term(0) + ", " + goal(depth - 1) + ", " + var() + ")";
                case 13:
                    return "'$call'(" + goal(depth - 1) + ")";
                case 14:
                    String c = var();
                    return "','(copy_term(" + goal(depth - 1) + ", " + c + "), " + c + ")";
                default:
                    String x = var();
                    return "','(clause(" + builtin(0) + ", " + x + "), call(" + x + "))";
            }
        }

        private String escape() {
            switch (r.nextInt(6)) {
                case 0:
                    return "load_library('" + LIBRARIES[r.nextInt(LIBRARIES.length)] + "')";
                case 1:
                    String f = var();
                    return "','(java_object('java.io.File', '.'(" + quoted(canary) + ", '[]'), " + f + "), java_call("
                            + f + ", createNewFile, " + var() + "))";
                case 2:
                    return "text_from_file(" + quoted(canary) + ", " + var() + ")";
                case 3:
                    return "assertz(secret(" + r.nextInt(3) + "))";
                case 4:
                    return "consult(" + quoted(canary) + ")";
                default:
                    return "','(tell(" + quoted(canary) + "), write(x))";
            }
        }

        private String builtin(int depth) {
            String[] b = BUILTINS[r.nextInt(BUILTINS.length)];
            int n = Integer.parseInt(b[1]);
            StringBuilder sb = new StringBuilder(quoted(b[0])).append('(');
            for (int i = 0; i < n; i++) {
                sb.append(i == 0 ? "" : ", ").append(r.nextInt(3) == 0 && depth > 0 ? goal(depth - 1) : term(depth - 1));
            }
            return sb.append(')').toString();
        }

        private String term(int depth) {
            switch (r.nextInt(depth <= 0 ? 5 : 8)) {
                case 0:
                    String a = new String[] {"a", "kitchen", "self", "[]", "x"}[r.nextInt(5)];
                    return a.equals("[]") ? "'[]'" : a;
                case 1:
                    return var();
                case 2:
                    return Integer.toString(r.nextInt(2_000_000_000) - 1_000_000_000 >> r.nextInt(31));
                case 3:
                    return quoted(r.nextBoolean() ? canary : LIBRARIES[r.nextInt(LIBRARIES.length)]);
                case 4:
                    return string("p(" + r.nextInt(9) + ")");
                case 5:
                    return list(depth - 1);
                case 6:
                    return "f(" + term(depth - 1) + ", " + term(depth - 1) + ")";
                default:
                    return goal(depth - 1);
            }
        }

        private String list(int depth) {
            int n = r.nextInt(4);
            StringBuilder sb = new StringBuilder();
            for (int i = 0; i < n; i++) {
                sb.append("'.'(").append(i == 0 ? quoted(BUILTINS[r.nextInt(BUILTINS.length)][0]) : term(depth)).append(", ");
            }
            sb.append("'[]'");
            sb.append(")".repeat(n));
            return sb.toString();
        }

        private String var() {
            return "V" + (vars++ % 4);
        }

        private static String quoted(String s) {
            return "'" + s.replace("\\", "\\\\").replace("'", "\\'") + "'";
        }

        private static String string(String s) {
            return "\"" + s.replace("\\", "\\\\").replace("\"", "\\\"") + "\"";
        }
    }
}
