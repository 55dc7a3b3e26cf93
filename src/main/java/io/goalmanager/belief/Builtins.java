package io.goalmanager.belief;

import alice.tuprolog.InvalidLibraryException;
import alice.tuprolog.InvalidTermException;
import alice.tuprolog.OperatorManager;
import alice.tuprolog.Parser;
import alice.tuprolog.Struct;

import java.util.HashSet;
import java.util.Set;

/**
 * What the belief's Prolog engines define: Java primitives ({@code is/2}, {@code =/2}, ... and the
 * withheld builtins that only refuse, {@code halt/0}, {@code assertz/1}, ...) and predicates
 * written in Prolog by their libraries ({@code member/2}, {@code findall/3}, ...). Queries on
 * these go to Prolog; store facts and theory clauses cannot redefine the primitives.
 *
 * <p>Read once from a throwaway engine built like every belief engine ({@link PrologSandbox}),
 * and then immutable (a constant of the library version, not shared mutable state).
 */
final class Builtins {

    private Builtins() {
    }

    private static final class Holder {
        static final Set<Functor> PRIMITIVES;
        static final Set<Functor> LIBRARY;
        /** The names of {@link #PRIMITIVES}: most facts' names are not among them, and asking costs no {@link Functor}. */
        static final Set<String> PRIMITIVE_NAMES;
        /** Never changed: handed out as clones. */
        static final OperatorManager OPERATORS;

        static {
            Set<Functor> prims = new HashSet<>();
            Set<Functor> lib = new HashSet<>();
            OperatorManager ops;
            try {
                BoundedProlog p = new BoundedProlog();
                PrologSandbox.install(p, new StoreBridge(), new QueryLibrary(p));
                ops = (OperatorManager) p.getOperatorManager().clone();
                EngineInfo info = PrologSandbox.describe(p);
                for (String key : info.primitives()) {
                    prims.add(functor(key));
                }
                for (String key : info.refused()) {
                    prims.add(functor(key));
                }
                for (String n : p.getCurrentLibraries()) {
                    String theory = p.getLibrary(n).getTheory();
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
            } catch (InvalidLibraryException | InvalidTermException e) {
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
            Set<String> names = new HashSet<>();
            for (Functor f : prims) {
                names.add(f.name());
            }
            PRIMITIVE_NAMES = Set.copyOf(names);
            OPERATORS = ops;
        }

        private static Functor functor(String key) {
            int slash = key.lastIndexOf('/');
            return new Functor(key.substring(0, slash), Integer.parseInt(key.substring(slash + 1)));
        }
    }

    /** A fresh operator table with the standard and library operators, to read Prolog text with. */
    static OperatorManager defaultOperators() {
        return (OperatorManager) Holder.OPERATORS.clone();
    }

    /** A predicate implemented in Java by the engine, or withheld by it (cannot be redefined by clauses). */
    static boolean isPrimitive(Functor f) {
        return Holder.PRIMITIVES.contains(f);
    }

    /** {@link #isPrimitive(Functor)} of {@code name/arity}, without making the functor when the name is no primitive's. */
    static boolean isPrimitive(String name, int arity) {
        return Holder.PRIMITIVE_NAMES.contains(name) && isPrimitive(new Functor(name, arity));
    }

    /** A predicate the engine's libraries define in Prolog. */
    static boolean isLibrary(Functor f) {
        return Holder.LIBRARY.contains(f);
    }

    static boolean isBuiltin(Functor f) {
        return isPrimitive(f) || isLibrary(f);
    }
}
