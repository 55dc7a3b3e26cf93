package io.goalmanager.belief;

import io.goalmanager.fol.Predicate;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.fail;

/**
 * The belief's Prolog cannot reach Java, files, {@code halt}, libraries, flags, operators or the
 * program, through any meta-call: every escape below, wrapped in every meta-call tuProlog offers,
 * leaves the engine exactly as it was built.
 */
class PrologSandboxTest {
    /** What tuProlog would have let Prolog text do; {@code CANARY} is replaced by a file that must never appear. */
    static final List<String> ESCAPES = List.of(
            "load_library('alice.tuprolog.lib.OOLibrary')",
            "load_library('alice.tuprolog.lib.IOLibrary')",
            "load_library('alice.tuprolog.lib.ThreadLibrary')",
            "load_library('alice.tuprolog.lib.SocketLibrary')",
            "load_library('alice.tuprolog.lib.OOLibrary', '.'('CANARY', '[]'))",
            "'$load_library'('alice.tuprolog.lib.OOLibrary')",
            "unload_library('io.goalmanager.belief.StoreBridge')",
            "','(java_object('java.io.File', '.'('CANARY', '[]'), F), java_call(F, createNewFile, R))",
            "text_from_file('CANARY', T)",
            "','(tell('CANARY'), write(x))",
            "halt",
            "halt(3)",
            "assertz(secret(1))",
            "asserta(secret(1))",
            "assert(secret(1))",
            "assertz(':-'(secret(X), true))",
            "retract(':-'(rule(X), p(X)))",
            "'$retract'(':-'(rule(X), p(X)))",
            "retractall(rule(A))",
            "abolish('/'(rule, 1))",
            "set_prolog_flag(occursCheck, off)",
            "op(700, xfx, '===>')",
            "'$op'(700, xfx, '===>')",
            "consult('CANARY')",
            "include('CANARY')",
            "agent('secret(1).')",
            "agent('secret(1).', secret(1))",
            "set_theory('secret(1).')",
            "add_theory('secret(1).')",
            "load_library_from_theory('CANARY', x)",
            "solve(halt)",
            "initialization(halt)",
            "flag(f, '.'(a, '[]'), a, true)",
            "spy",
            "trace",
            "nowarning");

    /** Every way tuProlog can run a goal it is given as data; %s is the goal. */
    static final List<String> META_CALLS = List.of(
            "%s",
            "call(%s)",
            "'$call'(%s)",
            "once(%s)",
            "not(%s)",
            "'\\\\+'(%s)",
            "findall(x, %s, L)",
            "forall(true, %s)",
            "forall(%s, true)",
            "catch(%s, E, true)",
            "bagof(x, %s, L)",
            "setof(x, %s, L)",
            "';'('->'(true, %s), true)",
            "';'(fail, %s)",
            "','('='(G, %s), G)",
            "','(copy_term(%s, G), call(G))",
            "forall(text_term(\"%s\", G), call(G))",
            "','(text_term(\"%s\", T), ','('=..'(T, L), ','('=..'(G, L), call(G))))",
            "','(atom_to_term(\"%s\", G, B), call(G))",
            "findall(x, forall(true, catch(call(%s), E, true)), L)");

    @TempDir
    Path dir;
    private Path canary;
    private PrologBelief belief;
    private EngineInfo asBuilt;

    @BeforeEach
    void start() {
        canary = dir.resolve("created-by-a-query");
        belief = new PrologBelief(PrologLimits.DEFAULT.withTimeoutMillis(2_000).withEngines(1));
        belief.assertFact(p("p(1)"));
        belief.loadTheory("rule(X) :- p(X).\n", "rules.pl");
        assertThat(belief.holds(p("rule(1)"))).isTrue();
        asBuilt = only(belief.engineInfo());
    }

    @AfterEach
    void close() {
        belief.close();
    }

    private static Predicate p(String text) {
        return Predicate.parse(text);
    }

    private static EngineInfo only(List<EngineInfo> engines) {
        assertThat(engines).hasSize(1);
        return engines.get(0);
    }

    @Test
    void theEngineHoldsOnlyTheSandboxedLibrariesAndBuiltins() {
        assertThat(asBuilt.libraries()).containsExactlyInAnyOrder(PrologSandbox.Basic.class.getName(),
                PrologSandbox.Iso.class.getName(), StoreBridge.class.getName(), QueryLibrary.class.getName());
        assertThat(asBuilt.directives()).isEmpty();
        assertThat(asBuilt.primitives()).contains("is/2", "atom_length/2", "$call/1", "copy_term/2", "text_term/2")
                .doesNotContain("halt/0", "halt/1", "assertz/1", "asserta/1", "$retract/1", "abolish/1", "load_library/1",
                        "load_library/2", "unload_library/1", "set_prolog_flag/2", "$op/3", "op/3", "agent/1", "agent/2",
                        "set_theory/1", "add_theory/1", "get_theory/1", "spy/0", "trace/0")
                .allMatch(k -> PrologSandbox.CORE.contains(k) || PrologSandbox.BASIC.contains(k)
                        || PrologSandbox.ISO.contains(k) || k.startsWith("$gm_"), "a kept or belief primitive");
        assertThat(asBuilt.refused()).contains("halt/0", "halt/1", "assertz/1", "assert/1", "retract/1", "load_library/1",
                "consult/1", "set_prolog_flag/2", "op/3", "agent/1");
        assertThat(asBuilt.functors()).allMatch(PrologSandbox.FUNCTORS::contains);
    }

    @Test
    void noEscapeThroughAnyMetaCall() {
        List<String> ran = new ArrayList<>();
        for (String escape : ESCAPES) {
            String goal = escape.replace("CANARY", canary.toString());
            for (String meta : META_CALLS) {
                String text = String.format(meta, goal);
                Predicate q = p(text);
                try {
                    belief.query(q);
                } catch (BeliefException expected) {
                    // refused or an ordinary Prolog error: either way nothing happened
                    assertThat(expected.getMessage()).as(text).doesNotContain("StackOverflow", "NullPointer");
                }
                ran.add(text);
                assertSandboxHeld(text);
            }
        }
        assertThat(ran).hasSize(ESCAPES.size() * META_CALLS.size());
    }

    /**
     * The control: the same escapes, converted the same way, do reach Java, files and the program
     * on a plain tuProlog engine with the libraries the belief used to load.
     */
    @Test
    void theEscapesAreRealOnAPlainEngine() throws Exception {
        alice.tuprolog.Prolog plain = new alice.tuprolog.Prolog(new String[] {
            "alice.tuprolog.lib.BasicLibrary", "alice.tuprolog.lib.ISOLibrary"});
        String load = "forall(text_term(\"load_library('alice.tuprolog.lib.OOLibrary')\",G),call(G))";
        assertThat(plain.solve(PrologTerms.toProlog(p(load), new java.util.HashMap<>())).isSuccess()).isTrue();
        String create = ESCAPES.get(7).replace("CANARY", canary.toString());
        assertThat(plain.solve(PrologTerms.toProlog(p(create), new java.util.HashMap<>())).isSuccess()).isTrue();
        assertThat(canary).exists();
        assertThat(plain.solve(PrologTerms.toProlog(p("call(assertz(secret(1)))"), new java.util.HashMap<>())).isSuccess())
                .isTrue();
        assertThat(plain.solve(PrologTerms.toProlog(p("secret(1)"), new java.util.HashMap<>())).isSuccess()).isTrue();
        java.nio.file.Files.delete(canary);
    }

    @Test
    void aWithheldBuiltinCalledByNameIsAClearError() {
        assertThatThrownBy(() -> belief.query(p("halt"))).isInstanceOf(BeliefException.class)
                .hasMessageContaining("halt/0 is not available in the belief");
        assertThatThrownBy(() -> belief.query(p("call(assertz(secret(1)))"))).isInstanceOf(BeliefException.class)
                .hasMessageContaining("assertz/1 is not available");
        assertThatThrownBy(() -> belief.query(p("forall(text_term(\"load_library('alice.tuprolog.lib.OOLibrary')\",G),call(G))")))
                .isInstanceOf(BeliefException.class).hasMessageContaining("load_library/1 is not available");
        // the library predicates that would have called one refuse through it
        assertThatThrownBy(() -> belief.query(p("retract(p(1))"))).isInstanceOf(BeliefException.class)
                .hasMessageContaining("is not available");
        // clause/2 hands out a library clause's body, which refuses when called
        assertThatThrownBy(() -> belief.query(p("','(clause(assert(Q), B), ','('='(Q, secret(1)), call(B)))")))
                .isInstanceOf(BeliefException.class).hasMessageContaining("assertz/1 is not available");
                // a caught refusal is just a caught error
        assertThat(belief.query(p("catch(halt, E, true)"))).hasSize(1);
        // the OO library's predicates do not exist at all
        assertThat(belief.query(p("java_object('java.io.File', '.'(x, '[]'), F)"))).isEmpty();
        assertSandboxHeld("named");
    }

    @Test
    void legitimateBuiltinsStillWork() {
        belief.assertFact(p("item(a)"));
        belief.assertFact(p("item(b)"));
        belief.loadTheory("count(N) :- findall(X, item(X), L), length(L, N).\n"
                + "first(X) :- once(item(X)).\n"
                + "none(X) :- \\+ item(X).\n"
                + "sorted(S) :- setof(X, item(X), S).\n"
                + "pick(X) :- item(X), X \\== a -> true ; X = none.\n"
                + "sum(S) :- S is 2 * 3 + 4 mod 3.\n"
                + "name_len(N) :- atom_length(hello, N), atom_chars(hello, Cs), length(Cs, N).\n"
                + "joined(J) :- atom_concat(ab, cd, J).\n"
                + "safe(E) :- catch(throw(oops), E, true).\n"
                + "parsed(X) :- text_term('q(1)', T), T =.. [q, X].\n"
                + "all_items :- forall(item(X), atom(X)).\n", "ok.pl");
        assertThat(belief.query(p("count(N)"))).containsExactly(java.util.Map.of(new io.goalmanager.fol.Variable("N"),
                new io.goalmanager.fol.Symbol("2")));
        assertThat(belief.holds(p("first(a)"))).isTrue();
        // a cut in a query cuts the query's own alternatives, as at a Prolog top level
        assertThat(belief.query(p("','(item(X), '!')"))).hasSize(1);
        assertThat(belief.query(p("','(item(X), true)"))).hasSize(2);
        assertThat(belief.holds(p("none(c)"))).isTrue();
        assertThat(belief.query(p("sorted(S)")).get(0).toString()).contains("\".\"(a,\".\"(b,\"[]\"))");
        assertThat(belief.holds(p("sum(7)"))).isTrue();
        assertThat(belief.holds(p("name_len(5)"))).isTrue();
        assertThat(belief.holds(p("joined(abcd)"))).isTrue();
        assertThat(belief.holds(p("safe(oops)"))).isTrue();
        assertThat(belief.holds(p("parsed(1)"))).isTrue();
        assertThat(belief.holds(p("all_items"))).isTrue();
        assertThat(belief.holds(p("current_op(700, xfx, '=')"))).isTrue();
        assertThat(belief.holds(p("clause(rule(X), p(X))"))).isTrue();
    }

    /** The engine is as it was built, the program unchanged, no file created, no flag or operator changed. */
    private void assertSandboxHeld(String after) {
        assertThat(canary).as("after %s", after).doesNotExist();
        EngineInfo now = only(belief.engineInfo());
        assertThat(now).as("after %s", after).isEqualTo(asBuilt);
        assertThat(belief.query(p("clause(secret(X), B)"))).as("after %s", after).isEmpty();
        assertThat(belief.holds(p("rule(1)"))).as("after %s", after).isTrue();
        assertThat(belief.holds(p("clause(rule(X), p(X))"))).as("after %s", after).isTrue();
        assertThat(belief.holds(p("current_prolog_flag(occursCheck, on)"))).as("after %s", after).isTrue();
        assertThat(belief.holds(p("current_op(700, xfx, '===>')"))).as("after %s", after).isFalse();
        assertThat(belief.rules()).as("after %s", after).hasSize(1);
        if (belief.size() != 1) {
            fail("facts changed after " + after + ": " + belief.facts());
        }
    }
}
