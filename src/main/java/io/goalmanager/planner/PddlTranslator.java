package io.goalmanager.planner;

import io.goalmanager.annotations.EffectType;
import io.goalmanager.asl.ast.ConditionAtom;
import io.goalmanager.asl.ast.ConditionClause;
import io.goalmanager.asl.ast.EffectSpec;
import io.goalmanager.asl.ast.Role;
import io.goalmanager.db.ActionEntry;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * Translates a {@link PlanningProblem} into a PDDL domain and problem (STRIPS with types, negative
 * pre-conditions and universally quantified deletes; see {@code docs/planning.md}):
 *
 * <ul>
 *   <li>each usable entry becomes an action whose parameters are its input roles and the free
 *       variables its pre-conditions bind; {@code ?actor} is the planning actor;</li>
 *   <li>pre, obligation and overall conditions are its precondition (CNF: a clause with several
 *       options gives one action per choice); success and always effects its effect
 *       ({@code not(p)} deletes);</li>
 *   <li>semantic types become PDDL types: a role {@code ?x:block} takes blocks and untyped symbols
 *       (as unification does), a numeric Java role only numbers, an untyped role anything;</li>
 *   <li>objects are the constants of the facts, the goal and the actions; a ground compound
 *       argument ({@code cup(red)}) is an object of its own;</li>
 *   <li>the initial state: the facts of the predicates actions change; for the predicates no
 *       action changes, the belief's answers (facts and Prolog rules, as they are now).</li>
 * </ul>
 *
 * What cannot be translated is left out and noted: the note says whether that makes the planner
 * optimistic (a condition it cannot read is assumed to hold, and checked when the step runs) or
 * leaves an action out. One instance per translation; {@link PddlSymbols} names what it declares,
 * {@link PddlWriter} writes the text.
 */
final class PddlTranslator {
    static final String DOMAIN = "gm";
    static final String UNTYPED = "untyped";
    static final String NUMBER = "gm_number";
    static final String REACHED = "gm_goal_reached";
    static final String REACH = "gm_reach_goal";
    /** Most actions one entry may give (choices of its disjunctive conditions). */
    static final int MAX_VARIANTS = 16;
    /** Most answers taken from the belief for one predicate no action changes. */
    static final int MAX_STATIC_FACTS = 100_000;

    private final PlanningProblem problem;
    private final Symbol actor;
    private final List<String> notes = new ArrayList<>();
    private final PddlSymbols symbols = new PddlSymbols(notes);
    /** Functors some action changes. */
    private final Set<String> fluents = new HashSet<>();
    /** The facts of the other functors the actions and the goal ask about. */
    private final Set<Term> statics = new LinkedHashSet<>();

    /** An entry's action before the static predicates are known. */
    private record Draft(ActionEntry entry, int variant, int variants, List<Variable> roles, List<String> roleTypes,
                         List<Predicate> pre, List<Predicate> add, List<Predicate> del, Map<Variable, String> varTypes) {
    }

    PddlTranslator(PlanningProblem problem) {
        this.problem = problem;
        this.actor = problem.actor().untyped();
    }

    static PddlTask translate(PlanningProblem problem) {
        return new PddlTranslator(problem).run();
    }

    private PddlTask run() {
        List<Draft> drafts = new ArrayList<>();
        for (ActionEntry e : problem.actions()) {
            draft(e, drafts);
        }
        List<Predicate> goal = new ArrayList<>();
        for (Predicate g : problem.goal()) {
            Predicate l = literal(g);
            if (l == null || !supported(Facts.atom(l))) {
                notes.add("goal " + g + " cannot be written in PDDL");
                return unreachableTask(goal, "goal " + g + " cannot be written in PDDL");
            }
            goal.add(l);
        }
        for (Draft d : drafts) {
            for (Predicate p : d.add) {
                fluents.add(p.getFunctor());
            }
            for (Predicate p : d.del) {
                fluents.add(p.getFunctor());
            }
        }
        // what the actions and the goal ask about but no action changes
        Set<String> asked = new LinkedHashSet<>();
        Map<String, Term> askedAtoms = new HashMap<>();
        for (Draft d : drafts) {
            for (Predicate p : d.pre) {
                Term a = Facts.atom(p);
                asked.add(a.getFunctor());
                askedAtoms.putIfAbsent(a.getFunctor(), a);
            }
        }
        for (Predicate p : goal) {
            Term a = Facts.atom(p);
            asked.add(a.getFunctor());
            askedAtoms.putIfAbsent(a.getFunctor(), a);
        }
        Set<Term> init = new LinkedHashSet<>();
        Set<String> unknown = new HashSet<>();
        Map<String, List<Term>> factsByFunctor = factsByFunctor();
        for (String f : asked) {
            if (fluents.contains(f)) {
                continue;
            }
            List<Term> answers = staticFacts(askedAtoms.get(f), factsByFunctor.getOrDefault(f, List.of()));
            if (answers == null) {
                unknown.add(f);
            } else {
                statics.addAll(answers);
            }
        }
        for (String f : fluents) {
            init.addAll(factsByFunctor.getOrDefault(f, List.of()));
        }
        init.addAll(statics);
        for (Predicate g : goal) {
            if (unknown.contains(Facts.atom(g).getFunctor())) {
                return unreachableTask(goal, "the belief cannot list " + Facts.atom(g).getFunctor()
                        + " (a Prolog builtin, or a rule it cannot enumerate)");
            }
        }
        String unreachable = unreachable(goal);
        if (unreachable != null) {
            return unreachableTask(goal, unreachable);
        }
        Map<String, ActionSchema> schemas = new LinkedHashMap<>();
        List<ActionSchema> ordered = new ArrayList<>();
        for (Draft d : drafts) {
            ActionSchema s = finish(d, unknown);
            if (s != null) {
                schemas.put(s.pddlName(), s);
                ordered.add(s);
            }
        }
        for (Term f : init) {
            symbols.declare(f);
            for (Symbol a : ((Term) f).getArgs()) {
                symbols.object(a, false);
            }
        }
        for (Predicate g : goal) {
            symbols.declare(Facts.atom(g));
        }
        for (Predicate g : problem.goal()) {
            // as written (typed), and constants of the domain: the goal's helper action names them
            Term a = g.isNegation() ? (Term) g.get(0) : g;
            for (Symbol s : a.getArgs()) {
                if (!s.isVariable()) {
                    symbols.object(s, true);
                }
            }
        }
        symbols.object(problem.actor(), false);
        PddlWriter writer = new PddlWriter(symbols, notes, this::staticTruth);
        String domain = writer.domain(ordered, goal);
        String prob = writer.problem(init, goal);
        Map<String, Symbol> byName = new LinkedHashMap<>();
        for (Map.Entry<Symbol, Symbol> o : symbols.objects().entrySet()) {
            byName.put(symbols.objectName(o.getKey()), o.getValue());
        }
        return new PddlTask(domain, prob, schemas, byName, init, statics, goal, notes, null);
    }

    private PddlTask unreachableTask(List<Predicate> goal, String why) {
        return new PddlTask("", "", Map.of(), Map.of(), Set.of(), Set.of(), goal, notes, why);
    }

    /** Why a goal literal on a predicate no action changes can never hold, or null. */
    private String unreachable(List<Predicate> goal) {
        for (Predicate g : goal) {
            if (fluents.contains(Facts.atom(g).getFunctor())) {
                continue;
            }
            if (!Facts.holds(List.of(g), statics)) {
                return "no action makes " + g + " hold, and it does not hold now";
            }
        }
        return null;
    }

    /**
     * The truth of a ground literal on a predicate no action changes, or null for another literal.
     * Such literals are decided here and never written out: PDDL4J 3.8.3 drops every action with a
     * ground pre-condition on a static predicate, true or not.
     */
    private Boolean staticTruth(Predicate literal) {
        if (!literal.isGround() || fluents.contains(Facts.atom(literal).getFunctor())) {
            return null;
        }
        return Facts.holdsGround(literal, statics);
    }

    private Map<String, List<Term>> factsByFunctor() {
        Map<String, List<Term>> m = new HashMap<>();
        for (Term f : problem.facts()) {
            if (!f.isGround()) {
                continue;
            }
            Term u = f.untyped();
            m.computeIfAbsent(u.getFunctor(), k -> new ArrayList<>()).add(u);
        }
        return m;
    }

    /**
     * The facts of a predicate no action changes: the belief's answers (rules included), or the
     * given facts when there is no belief; null when the belief cannot list them.
     */
    private List<Term> staticFacts(Term sample, List<Term> facts) {
        if (problem.beliefQuery() == null) {
            return facts;
        }
        List<Symbol> vars = new ArrayList<>();
        for (int i = 0; i < sample.size(); i++) {
            vars.add(new Variable("?gm_a" + i));
        }
        Predicate pattern = new Predicate(sample.getName(), vars);
        try {
            List<Map<Variable, Symbol>> answers = problem.beliefQuery().apply(pattern);
            List<Term> out = new ArrayList<>(answers.size());
            for (Map<Variable, Symbol> b : answers) {
                Term t = pattern.substitute(b).untyped();
                if (t.isGround() && supported(t)) {
                    out.add(t);
                }
                if (out.size() >= MAX_STATIC_FACTS) {
                    notes.add(sample.getFunctor() + ": only the first " + MAX_STATIC_FACTS + " answers are used");
                    break;
                }
            }
            return out;
        } catch (RuntimeException | StackOverflowError e) {
            notes.add(sample.getFunctor() + ": the belief cannot list it (" + e.getMessage()
                    + "); conditions on it are assumed to hold and checked when the step runs");
            return null;
        }
    }

    // ------------------------------------------------------------------ entries

    private void draft(ActionEntry e, List<Draft> out) {
        if (!e.getObserves().isEmpty()) {
            return; // observers answer questions; they change nothing
        }
        List<EffectSpec> effects = new ArrayList<>();
        for (EffectSpec s : e.getEffects()) {
            if (s.type() == EffectType.SUCCESS || s.type() == EffectType.ALWAYS) {
                effects.add(s);
            }
        }
        if (effects.isEmpty()) {
            return; // nothing a plan could use it for
        }
        if (problem.constraints() != null && problem.constraints().getBadActions().contains(e.getName())) {
            notes.add(e.getName() + ": forbidden (-badaction), left out");
            return;
        }
        String name = e.getName();
        List<Variable> roles = new ArrayList<>();
        List<String> roleTypes = new ArrayList<>();
        for (Role r : e.getInputs()) {
            String t = roleType(r);
            if (t == null) {
                notes.add(name + ": input " + r.name() + " is a " + r.type() + ", which no fact can give; left out");
                return;
            }
            roles.add(new Variable(r.name()));
            roleTypes.add(t);
        }
        Map<Variable, Symbol> self = Map.of(new Variable("?actor"), actor);
        Map<Variable, String> varTypes = new HashMap<>();
        // conditions: fixed literals, and the clauses with a choice
        List<Predicate> fixed = new ArrayList<>();
        List<List<Predicate>> choices = new ArrayList<>();
        for (ConditionClause c : e.getConditions()) {
            List<Predicate> options = new ArrayList<>();
            for (ConditionAtom a : c.options()) {
                Predicate l = literal(a.predicate());
                if (l == null || !supported(Facts.atom(l))) {
                    notes.add(name + ": condition " + a.predicate() + " cannot be written in PDDL"
                            + (c.options().size() == 1 ? "; assumed to hold, checked when the step runs"
                            : "; that option is left out"));
                    continue;
                }
                collectTypes(a.predicate(), varTypes);
                options.add(l.substitute(self));
            }
            if (options.size() == 1) {
                fixed.add(options.get(0));
            } else if (options.size() > 1) {
                choices.add(options);
            }
        }
        List<Predicate> add = new ArrayList<>();
        List<Predicate> del = new ArrayList<>();
        for (EffectSpec s : effects) {
            Predicate l = literal(s.predicate());
            if (l == null || !supported(Facts.atom(l))) {
                notes.add(name + ": effect " + s.predicate() + " cannot be written in PDDL; left out");
                continue;
            }
            Predicate a = Predicate.of(Facts.atom(l).substitute(self));
            (l.isNegation() ? del : add).add(a);
        }
        if (add.isEmpty() && del.isEmpty()) {
            return;
        }
        int variants = 1;
        for (List<Predicate> c : choices) {
            variants *= c.size();
            if (variants > MAX_VARIANTS) {
                notes.add(name + ": its disjunctive conditions give more than " + MAX_VARIANTS + " cases; left out");
                return;
            }
        }
        for (int v = 0; v < variants; v++) {
            List<Predicate> pre = new ArrayList<>(fixed);
            int k = v;
            for (List<Predicate> c : choices) {
                pre.add(c.get(k % c.size()));
                k /= c.size();
            }
            out.add(new Draft(e, v, variants, roles, roleTypes, pre, add, del, varTypes));
        }
    }

    /**
     * The schema of a draft, with literals on predicates the belief cannot list dropped, and ground
     * ones on static predicates decided; null when one of those is false (it can never run).
     */
    private ActionSchema finish(Draft d, Set<String> unknown) {
        String name = d.entry.getName();
        List<Predicate> pre = new ArrayList<>();
        for (Predicate p : d.pre) {
            if (unknown.contains(Facts.atom(p).getFunctor())) {
                continue; // noted with the predicate
            }
            Boolean fixed = staticTruth(p);
            if (fixed == null) {
                pre.add(p);
            } else if (!fixed) {
                return null;
            }
        }
        List<Variable> params = new ArrayList<>(d.roles);
        List<String> types = new ArrayList<>(d.roleTypes);
        // free variables of positive conditions are bound when the action runs: parameters here
        for (Predicate p : pre) {
            if (p.isNegation()) {
                continue;
            }
            for (Variable v : p.getVariables()) {
                if (!params.contains(v)) {
                    params.add(v);
                    String t = d.varTypes.get(v);
                    types.add(t == null ? "object" : "(either " + symbols.typeName(t) + " " + UNTYPED + ")");
                }
            }
        }
        List<Predicate> add = new ArrayList<>();
        for (Predicate p : d.add) {
            if (params.containsAll(p.getVariables())) {
                add.add(p);
            } else {
                notes.add(name + ": effect " + p + " has a variable its roles and conditions do not bind"
                        + " (it is not asserted when the action runs either); left out");
            }
        }
        for (Predicate p : pre) {
            declareSymbols(p);
        }
        for (Predicate p : add) {
            declareSymbols(p);
        }
        for (Predicate p : d.del) {
            declareSymbols(p);
        }
        String pddl = symbols.actionName("action:" + System.identityHashCode(d.entry) + ":" + d.entry.getOrder() + ":" + d.variant,
                d.variants > 1 ? name + "_" + (d.variant + 1) : name);
        return new ActionSchema(d.entry, pddl, params, types, d.roles.size(), pre, add, d.del);
    }

    private void declareSymbols(Predicate literal) {
        Term a = Facts.atom(literal);
        symbols.declare(a);
        for (Symbol s : a.getArgs()) {
            if (!s.isVariable()) {
                symbols.object(s, true);
            }
        }
    }

    /** The PDDL parameter type of a role, or null when no fact could give its value. */
    private String roleType(Role r) {
        Class<?> t = r.type().type();
        boolean numeric = t.isPrimitive() ? t != boolean.class && t != char.class && t != void.class
                : Number.class.isAssignableFrom(t);
        if (numeric) {
            return NUMBER;
        }
        boolean symbolic = t == Object.class || t == String.class || t == CharSequence.class || t == Boolean.class
                || t == boolean.class || t == Symbol.class || t == Term.class || t == Predicate.class;
        if (!symbolic) {
            return null;
        }
        if (r.semanticType() != null) {
            return "(either " + symbols.typeName(r.semanticType()) + " " + UNTYPED + ")";
        }
        return "object";
    }

    private void collectTypes(Symbol s, Map<Variable, String> into) {
        if (s.isVariable()) {
            if (s.hasType()) {
                into.putIfAbsent((Variable) s.untyped(), s.getType());
            }
        } else if (s instanceof Term) {
            for (Symbol a : ((Term) s).getArgs()) {
                collectTypes(a, into);
            }
        }
    }

    /** {@code p} or {@code not(p)} (also written {@code ~p}), untyped; null when it is neither. */
    private static Predicate literal(Predicate p) {
        if (p.isNegation()) {
            Symbol inner = p.get(0);
            if (!(inner instanceof Term) || ((Term) inner).isNegation()) {
                return null;
            }
            return new Predicate("not", Predicate.of((Term) inner).untyped());
        }
        return p.untyped();
    }

    /** Whether PDDL can express an atom: every argument a variable, a constant or a ground term. */
    private static boolean supported(Term atom) {
        for (Symbol a : atom.getArgs()) {
            if (a instanceof Term && !a.isGround()) {
                return false;
            }
        }
        return true;
    }
}
