package io.goalmanager.belief;

import alice.tuprolog.BuiltIn;
import alice.tuprolog.InvalidLibraryException;
import alice.tuprolog.Library;
import alice.tuprolog.OperatorManager;
import alice.tuprolog.Parser;
import alice.tuprolog.PrimitiveInfo;
import alice.tuprolog.Prolog;
import alice.tuprolog.Struct;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * What the embedded Prolog already defines: Java primitives ({@code is/2}, {@code =/2}, ...) and
 * predicates written in Prolog by its libraries ({@code member/2}, {@code findall/3}, ...).
 *
 * <p>Read once from a throwaway engine loaded with the same libraries the belief uses, and then
 * immutable (a constant of the library version, not shared mutable state).
 */
final class Builtins {
    /** The tuProlog libraries every belief engine loads: no I/O and no Java access from Prolog text. */
    static final String[] LIBRARIES = {"alice.tuprolog.lib.BasicLibrary", "alice.tuprolog.lib.ISOLibrary"};

    /** Builtins that change the Prolog database behind the belief's back: refused in queries. */
    private static final Set<Functor> DATABASE_CHANGERS = Set.of(
            new Functor("assert", 1), new Functor("asserta", 1), new Functor("assertz", 1),
            new Functor("retract", 1), new Functor("retractall", 1), new Functor("abolish", 1),
            new Functor("$retract", 1), new Functor("set_theory", 1), new Functor("add_theory", 1),
            new Functor("load_library", 1), new Functor("load_library", 2), new Functor("unload_library", 1),
            new Functor("load_library_from_theory", 2), new Functor("consult", 1), new Functor("op", 3),
            new Functor("set_prolog_flag", 2), new Functor("agent", 1), new Functor("agent", 2));

    private Builtins() {
    }

    private static final class Holder {
        static final Set<Functor> PRIMITIVES;
        static final Set<Functor> LIBRARY;
        /** Never changed: handed out as clones. */
        static final OperatorManager OPERATORS;

        static {
            Set<Functor> prims = new HashSet<>();
            Set<Functor> lib = new HashSet<>();
            OperatorManager ops;
            try {
                Prolog p = new Prolog(LIBRARIES);
                ops = (OperatorManager) p.getOperatorManager().clone();
                List<Library> libs = new ArrayList<>();
                for (String n : p.getCurrentLibraries()) {
                    libs.add(p.getLibrary(n));
                }
                libs.add(new BuiltIn(p));
                for (Library l : libs) {
                    for (Map.Entry<Integer, List<PrimitiveInfo>> e : l.getPrimitives().entrySet()) {
                        if (e.getKey() != PrimitiveInfo.PREDICATE) {
                            continue;
                        }
                        for (PrimitiveInfo pi : e.getValue()) {
                            String key = pi.getKey();
                            int slash = key.lastIndexOf('/');
                            prims.add(new Functor(key.substring(0, slash), Integer.parseInt(key.substring(slash + 1))));
                        }
                    }
                    String theory = l.getTheory();
                    if (theory == null || theory.isEmpty()) {
                        continue;
                    }
                    Parser parser = new Parser(p.getOperatorManager(), theory);
                    for (alice.tuprolog.Term t = parser.nextTerm(true); t != null; t = parser.nextTerm(true)) {
                        if (!(t instanceof Struct)) {
                            continue;
                        }
                        Struct s = (Struct) t;
                        if (s.getName().equals(":-") && s.getArity() == 1) {
                            continue;
                        }
                        if (s.getName().equals(":-") && s.getArity() == 2 && s.getArg(0).getTerm() instanceof Struct) {
                            s = (Struct) s.getArg(0).getTerm();
                        }
                        lib.add(new Functor(s.getName(), s.getArity()));
                    }
                }
            } catch (InvalidLibraryException e) {
                throw new ExceptionInInitializerError(e);
            }
            // the control constructs the engine handles itself
            for (String c : new String[] {",", ";", "->", "|"}) {
                prims.add(new Functor(c, 2));
            }
            prims.add(new Functor("call", 1));
            prims.add(new Functor("\\+", 1));
            lib.removeAll(prims);
            PRIMITIVES = Set.copyOf(prims);
            LIBRARY = Set.copyOf(lib);
            OPERATORS = ops;
        }
    }

    /** A fresh operator table with the standard and library operators, to read Prolog text with. */
    static OperatorManager defaultOperators() {
        return (OperatorManager) Holder.OPERATORS.clone();
    }

    /** A predicate implemented in Java by the engine (cannot be redefined by clauses). */
    static boolean isPrimitive(Functor f) {
        return Holder.PRIMITIVES.contains(f);
    }

    /** A predicate the engine's libraries define in Prolog. */
    static boolean isLibrary(Functor f) {
        return Holder.LIBRARY.contains(f);
    }

    static boolean isBuiltin(Functor f) {
        return isPrimitive(f) || isLibrary(f);
    }

    static boolean changesDatabase(Functor f) {
        return DATABASE_CHANGERS.contains(f);
    }
}
