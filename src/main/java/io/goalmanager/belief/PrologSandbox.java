package io.goalmanager.belief;

import alice.tuprolog.InvalidLibraryException;
import alice.tuprolog.Library;
import alice.tuprolog.PrimitiveInfo;
import alice.tuprolog.PrimitiveManager;
import alice.tuprolog.Prolog;
import alice.tuprolog.Term;
import alice.tuprolog.lib.BasicLibrary;
import alice.tuprolog.lib.ISOLibrary;

import java.lang.reflect.Field;
import java.lang.reflect.Method;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;

/**
 * Builds the engine a belief evaluates Prolog in from the primitives it needs, and nothing else.
 *
 * <p>Capabilities, not a deny list: a tuProlog primitive (a builtin written in Java) is in the
 * engine only when it is named below. The ones left out are not in its primitive table at all,
 * so no text can reach them, through {@code call/1}, {@code findall/3}, {@code catch/3},
 * {@code text_term/2}, {@code =..} or any other meta-call: a goal is looked up in that table when
 * it runs. Left out are everything that halts the JVM ({@code halt/0,1}), changes the program
 * ({@code assertz/1}, {@code $retract/1}, {@code abolish/1}, {@code set_theory/1}, ...), loads or
 * unloads libraries (and with them Java access, files, sockets and threads: the OO, IO, socket
 * and thread libraries are never loaded and cannot be), changes flags or operators, starts agents,
 * or toggles tracing. In their place stands a {@link Refusal} that raises a permission error, for
 * a clear message. The I/O, Java, DCG and thread libraries are never loaded.
 *
 * <p>Kept: control ({@code ,} {@code ;} {@code ->} {@code \+} {@code !} {@code call/1}
 * {@code catch/3} {@code throw/1} {@code findall/3} {@code bagof/3} {@code setof/3}
 * {@code forall/2}), unification and comparison, type checks, arithmetic, atoms and lists
 * ({@code atom_length/2}, {@code atom_chars/2}, {@code sub_atom/5}, {@code member/2},
 * {@code append/3}, {@code length/2}, ...), reading clauses, operators and flags
 * ({@code clause/2}, {@code current_op/3}, {@code current_prolog_flag/2}), {@code text_term/2}.
 *
 * <p>The order matters, because tuProlog binds the goals of a library's clauses to primitives
 * when it loads them: the built-in primitives are cut down first, then the (filtered) libraries
 * are loaded, then the directives (used only while loading) go.
 */
final class PrologSandbox {
    /** Primitives of tuProlog's core ({@code alice.tuprolog.BuiltIn}) a belief keeps. */
    static final Set<String> CORE = Set.of(
            "!/0", "cut/0", "true/0", "fail/0", ",/2", "comma/2", "=/2", "unify/2", "\\=/2", "deunify/2",
            "is/2", "copy_term/2", "$call/1", "$find/2", "$append/2", "$tolist/2", "$fromlist/2",
            "get_prolog_flag/2", "flag_list/1");

    /** Predicates of {@code BasicLibrary} a belief keeps. */
    static final Set<String> BASIC = Set.of(
            "atom/1", "atomic/1", "compound/1", "constant/1", "float/1", "integer/1", "number/1", "var/1",
            "nonvar/1", "ground/1", "list/1",
            "expression_equality/2", "expression_greater_than/2", "expression_less_than/2",
            "expression_greater_or_equal_than/2", "expression_less_or_equal_than/2",
            "term_equality/2", "term_greater_than/2", "term_less_than/2",
            "text_concat/3", "text_term/2", "num_atom/2", "throw/1", "get_operators_list/1",
            "all_solutions_predicates_guard/3", "arg_guard/3", "call_guard/1", "clause_guard/2", "delete_guard/3",
            "element_guard/3", "member_guard/2", "reverse_guard/2", "iterated_goal_term/2",
            "$s_next0/3", "$wt_copyAndRetainFreeVar/2", "$wt_unify/3");

    /** Predicates of {@code ISOLibrary} a belief keeps. */
    static final Set<String> ISO = Set.of("atom_chars/2", "atom_length/2", "char_code/2", "sub_atom_guard/5");

    /** Evaluable functors (arithmetic) of both libraries: all of them. */
    static final Set<String> FUNCTORS = Set.of(
            "+/1", "+/2", "-/1", "-/2", "*/2", "//2", "///2", "**/2", "<</2", ">>/2", "/\\/2", "\\//2", "\\/1",
            "expression_plus/1", "expression_plus/2", "expression_minus/1", "expression_minus/2",
            "expression_multiply/2", "expression_div/2", "expression_integer_div/2", "expression_pow/2",
            "expression_bitwise_and/2", "expression_bitwise_or/2", "expression_bitwise_not/1",
            "expression_bitwise_shift_left/2", "expression_bitwise_shift_right/2",
            "abs/1", "atan/1", "ceiling/1", "cos/1", "div/2", "exp/1", "float/1", "float_fractional_part/1",
            "float_integer_part/1", "floor/1", "log/1", "mod/2", "rem/2", "round/1", "sign/1", "sin/1", "sqrt/1",
            "truncate/1");

    /** Withheld library predicates written in Prolog that call a withheld primitive: refused by name. */
    private static final Set<String> WITHHELD_CLAUSES = Set.of("assert/1", "retract/1", "retractall/1");

    private PrologSandbox() {
    }

    /** {@code BasicLibrary} with only the kept predicates (its Prolog clauses unchanged). */
    static final class Basic extends BasicLibrary {
        private static final long serialVersionUID = 1L;

        @Override
        public Map<Integer, List<PrimitiveInfo>> getPrimitives() {
            return keep(super.getPrimitives(), BASIC);
        }
    }

    /** {@code ISOLibrary} with only the kept predicates (its Prolog clauses unchanged). */
    static final class Iso extends ISOLibrary {
        private static final long serialVersionUID = 1L;

        @Override
        public Map<Integer, List<PrimitiveInfo>> getPrimitives() {
            return keep(super.getPrimitives(), ISO);
        }
    }

    private static Map<Integer, List<PrimitiveInfo>> keep(Map<Integer, List<PrimitiveInfo>> all, Set<String> predicates) {
        Map<Integer, List<PrimitiveInfo>> out = new HashMap<>();
        out.put(PrimitiveInfo.DIRECTIVE, new ArrayList<>());
        out.put(PrimitiveInfo.PREDICATE, filter(all.get(PrimitiveInfo.PREDICATE), predicates));
        out.put(PrimitiveInfo.FUNCTOR, filter(all.get(PrimitiveInfo.FUNCTOR), FUNCTORS));
        return out;
    }

    private static List<PrimitiveInfo> filter(List<PrimitiveInfo> in, Set<String> keys) {
        List<PrimitiveInfo> out = new ArrayList<>();
        for (PrimitiveInfo p : in) {
            if (keys.contains(p.getKey())) {
                out.add(p);
            }
        }
        return out;
    }

    /**
     * Cuts {@code prolog} (fresh: only tuProlog's core loaded) down to the kept primitives, loads
     * the filtered libraries and then {@code own}, and checks the result.
     *
     * @throws IllegalStateException when the engine does not come out as expected (another
     *     tuProlog version): better no belief than an open one
     */
    static void install(BoundedProlog prolog, Library... own) throws InvalidLibraryException {
        Tables t = new Tables(prolog.getPrimitiveManager());
        // the core's withheld predicates go before any library clause is bound to them
        Set<String> withheld = new TreeSet<>(t.predicates.keySet());
        withheld.removeAll(CORE);
        t.predicates.keySet().retainAll(CORE);
        t.functors.clear();
        withheld.addAll(absent(new BasicLibrary(), BASIC));
        withheld.addAll(absent(new ISOLibrary(), ISO));
        withheld.addAll(WITHHELD_CLAUSES);
        // the core's directives, as goals: consult/1, load_library/1, solve/1, flag/4, ...
        Set<String> directives = new TreeSet<>(t.directives.keySet());
        for (String key : withheld) {
            refuse(prolog, t, key);
        }
        prolog.loadLibrary(new Basic());
        prolog.loadLibrary(new Iso());
        for (Library l : own) {
            prolog.loadLibrary(l);
        }
        // directives are only run while a theory is consulted, and the belief never consults one
        t.directives.clear();
        for (String key : directives) {
            if (!t.predicates.containsKey(key)) {
                refuse(prolog, t, key);
            }
        }
        verify(prolog, t, own);
    }

    /** The predicates of {@code lib} not kept. */
    private static Set<String> absent(Library lib, Set<String> kept) {
        Set<String> out = new TreeSet<>();
        for (PrimitiveInfo p : lib.getPrimitives().get(PrimitiveInfo.PREDICATE)) {
            if (!kept.contains(p.getKey())) {
                out.add(p.getKey());
            }
        }
        return out;
    }

    private static void refuse(BoundedProlog prolog, Tables t, String key) {
        Refusal r = new Refusal(prolog, key);
        int arity = Integer.parseInt(key.substring(key.lastIndexOf('/') + 1));
        if (arity > Refusal.MAX_ARITY) {
            throw new IllegalStateException("no refusal of arity " + arity + " for " + key);
        }
        try {
            Class<?>[] params = new Class<?>[arity];
            Arrays.fill(params, Term.class);
            Method m = Refusal.class.getMethod("refused_" + arity, params);
            t.predicates.put(key, new PrimitiveInfo(PrimitiveInfo.PREDICATE, key, r, m, arity));
        } catch (NoSuchMethodException e) {
            throw new IllegalStateException(e);
        }
    }

    /** Checks the finished engine: only kept primitives or refusals, only the expected libraries. */
    private static void verify(Prolog prolog, Tables t, Library[] own) {
        Set<String> libs = new TreeSet<>(Arrays.asList(prolog.getCurrentLibraries()));
        Set<String> expected = new TreeSet<>(List.of(Basic.class.getName(), Iso.class.getName()));
        Set<String> ownKeys = new TreeSet<>();
        for (Library l : own) {
            expected.add(l.getName());
            for (PrimitiveInfo p : l.getPrimitives().get(PrimitiveInfo.PREDICATE)) {
                ownKeys.add(p.getKey());
            }
        }
        if (!libs.equals(expected)) {
            throw new IllegalStateException("Prolog sandbox: unexpected libraries " + libs);
        }
        if (!t.directives.isEmpty()) {
            throw new IllegalStateException("Prolog sandbox: directives left " + t.directives.keySet());
        }
        for (Map.Entry<String, PrimitiveInfo> e : t.predicates.entrySet()) {
            String k = e.getKey();
            boolean ok = CORE.contains(k) || BASIC.contains(k) || ISO.contains(k) || ownKeys.contains(k)
                    || e.getValue().getSource() instanceof Refusal;
            if (!ok) {
                throw new IllegalStateException("Prolog sandbox: unexpected primitive " + k);
            }
        }
        for (String k : t.functors.keySet()) {
            if (!FUNCTORS.contains(k)) {
                throw new IllegalStateException("Prolog sandbox: unexpected functor " + k);
            }
        }
    }

    /** The names of the libraries and the primitive table of an engine (for tests and diagnostics). */
    static EngineInfo describe(Prolog prolog) {
        Tables t = new Tables(prolog.getPrimitiveManager());
        Set<String> allowed = new TreeSet<>();
        Set<String> refused = new TreeSet<>();
        synchronized (t.predicates) {
            for (Map.Entry<String, PrimitiveInfo> e : t.predicates.entrySet()) {
                (e.getValue().getSource() instanceof Refusal ? refused : allowed).add(e.getKey());
            }
        }
        Set<String> functors;
        Set<String> directives;
        synchronized (t.functors) {
            functors = new TreeSet<>(t.functors.keySet());
        }
        synchronized (t.directives) {
            directives = new TreeSet<>(t.directives.keySet());
        }
        return new EngineInfo(List.of(prolog.getCurrentLibraries()), allowed, refused, functors, directives);
    }

    /** tuProlog's primitive tables: name/arity to primitive, per kind. */
    private static final class Tables {
        final Map<String, PrimitiveInfo> directives;
        final Map<String, PrimitiveInfo> predicates;
        final Map<String, PrimitiveInfo> functors;

        @SuppressWarnings("unchecked")
        Tables(PrimitiveManager pm) {
            try {
                directives = (Map<String, PrimitiveInfo>) field(pm, "directiveHashMap");
                predicates = (Map<String, PrimitiveInfo>) field(pm, "predicateHashMap");
                functors = (Map<String, PrimitiveInfo>) field(pm, "functorHashMap");
            } catch (ReflectiveOperationException | ClassCastException e) {
                throw new IllegalStateException("Prolog sandbox: cannot reach tuProlog's primitive tables", e);
            }
        }

        private static Object field(PrimitiveManager pm, String name) throws ReflectiveOperationException {
            Field f = PrimitiveManager.class.getDeclaredField(name);
            f.setAccessible(true);
            return f.get(pm);
        }
    }
}
