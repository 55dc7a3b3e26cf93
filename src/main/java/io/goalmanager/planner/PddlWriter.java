package io.goalmanager.planner;

import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.function.Function;

import static io.goalmanager.planner.PddlTranslator.DOMAIN;
import static io.goalmanager.planner.PddlTranslator.NUMBER;
import static io.goalmanager.planner.PddlTranslator.REACH;
import static io.goalmanager.planner.PddlTranslator.REACHED;
import static io.goalmanager.planner.PddlTranslator.UNTYPED;

/**
 * Writes a translation as PDDL text: the domain (types, constants, predicates, one action per
 * schema, and the helper action of an existential goal) and the problem (objects, initial state,
 * goal). Literals on predicates no action changes that were decided during the translation are
 * not written (PDDL4J would drop every action that has one).
 */
final class PddlWriter {
    private final PddlSymbols symbols;
    private final List<String> notes;
    private final Function<Predicate, Boolean> staticTruth;

    /**
     * @param notes       written as comments at the top of the domain
     * @param staticTruth the truth of a literal decided during the translation, null when it is not
     */
    PddlWriter(PddlSymbols symbols, List<String> notes, Function<Predicate, Boolean> staticTruth) {
        this.symbols = symbols;
        this.notes = notes;
        this.staticTruth = staticTruth;
    }

    String domain(List<ActionSchema> schemas, List<Predicate> goal) {
        StringBuilder sb = new StringBuilder();
        for (String n : notes) {
            sb.append("; ").append(n.replace('\n', ' ')).append('\n');
        }
        sb.append("(define (domain ").append(DOMAIN).append(")\n");
        sb.append("  (:requirements :strips :typing :negative-preconditions :universal-preconditions"
                + " :conditional-effects)\n");
        sb.append("  (:types ").append(UNTYPED);
        for (String t : new ArrayList<>(symbols.semanticTypes())) {
            sb.append(' ').append(symbols.typeName(t));
        }
        sb.append(" - object ").append(NUMBER).append(" - ").append(UNTYPED).append(")\n");
        if (!symbols.domainConstants().isEmpty()) {
            sb.append("  (:constants");
            for (Symbol c : symbols.domainConstants()) {
                sb.append(' ').append(symbols.objectName(c)).append(" - ").append(symbols.objectType(c));
            }
            sb.append(")\n");
        }
        sb.append("  (:predicates");
        for (Term p : symbols.predicates()) {
            sb.append(" (").append(symbols.predicateName(p));
            for (int i = 0; i < p.size(); i++) {
                sb.append(" ?a").append(i);
            }
            sb.append(')');
        }
        sb.append(" (").append(REACHED).append("))\n");
        for (ActionSchema s : schemas) {
            Map<Variable, String> vars = new HashMap<>();
            Set<String> used = new HashSet<>();
            sb.append("  (:action ").append(s.pddlName()).append("\n    :parameters (");
            for (int i = 0; i < s.params().size(); i++) {
                sb.append(i == 0 ? "" : " ").append(var(s.params().get(i), vars, used)).append(" - ")
                        .append(s.paramTypes().get(i));
            }
            sb.append(")\n    :precondition (and");
            for (Predicate p : s.pre()) {
                sb.append(' ');
                literalText(p, vars, used, sb);
            }
            sb.append(")\n    :effect (and");
            for (Predicate p : s.add()) {
                sb.append(' ');
                atomText(p, vars, sb);
            }
            for (Predicate p : s.del()) {
                sb.append(' ');
                literalText(new Predicate("not", p), vars, used, sb);
            }
            sb.append("))\n");
        }
        // an existential goal: a helper action whose precondition is the goal
        if (hasVariables(goal)) {
            Map<Variable, String> vars = new HashMap<>();
            Set<String> used = new HashSet<>();
            List<Variable> params = new ArrayList<>();
            for (Predicate g : goal) {
                if (!g.isNegation()) {
                    for (Variable v : g.getVariables()) {
                        if (!params.contains(v)) {
                            params.add(v);
                        }
                    }
                }
            }
            sb.append("  (:action ").append(REACH).append("\n    :parameters (");
            for (int i = 0; i < params.size(); i++) {
                sb.append(i == 0 ? "" : " ").append(var(params.get(i), vars, used)).append(" - object");
            }
            sb.append(")\n    :precondition (and");
            for (Predicate g : goal) {
                if (staticTruth.apply(g) == null) {
                    sb.append(' ');
                    literalText(g, vars, used, sb);
                }
            }
            sb.append(")\n    :effect (").append(REACHED).append("))\n");
        }
        return sb.append(")\n").toString();
    }

    String problem(Set<Term> init, List<Predicate> goal) {
        StringBuilder sb = new StringBuilder("(define (problem gm-goal)\n  (:domain ").append(DOMAIN).append(")\n");
        List<Symbol> own = new ArrayList<>();
        for (Symbol o : symbols.objects().keySet()) {
            if (!symbols.domainConstants().contains(o)) {
                own.add(o);
            }
        }
        if (!own.isEmpty()) {
            sb.append("  (:objects");
            for (Symbol o : own) {
                sb.append(' ').append(symbols.objectName(o)).append(" - ").append(symbols.objectType(o));
            }
            sb.append(")\n");
        }
        sb.append("  (:init");
        for (Term f : init) {
            sb.append(' ');
            atomText(f, Map.of(), sb);
        }
        sb.append(")\n  (:goal (and");
        if (hasVariables(goal)) {
            sb.append(" (").append(REACHED).append(')');
        } else {
            for (Predicate g : goal) {
                if (staticTruth.apply(g) == null) { // the others hold: unreachable() said so
                    sb.append(' ');
                    literalText(g, new HashMap<>(), new HashSet<>(), sb);
                }
            }
        }
        return sb.append(")))\n").toString();
    }

    private static boolean hasVariables(List<Predicate> goal) {
        for (Predicate g : goal) {
            if (!g.isGround()) {
                return true;
            }
        }
        return false;
    }

    /** A literal; a negated one with variables of its own is universal: {@code (forall (?x) (not (p ?x)))}. */
    private void literalText(Predicate l, Map<Variable, String> vars, Set<String> used, StringBuilder sb) {
        if (!l.isNegation()) {
            atomText(l, vars, sb);
            return;
        }
        Term a = Facts.atom(l);
        List<Variable> own = new ArrayList<>();
        for (Variable v : a.getVariables()) {
            if (!vars.containsKey(v)) {
                own.add(v);
            }
        }
        if (!own.isEmpty()) {
            Map<Variable, String> inner = new HashMap<>(vars);
            sb.append("(forall (");
            for (int i = 0; i < own.size(); i++) {
                sb.append(i == 0 ? "" : " ").append(var(own.get(i), inner, used)).append(" - object");
            }
            sb.append(") (not ");
            atomText(a, inner, sb);
            sb.append("))");
            return;
        }
        sb.append("(not ");
        atomText(a, vars, sb);
        sb.append(')');
    }

    private void atomText(Term a, Map<Variable, String> vars, StringBuilder sb) {
        sb.append('(').append(symbols.predicateName(a));
        for (Symbol s : a.getArgs()) {
            sb.append(' ');
            if (s.isVariable()) {
                String v = vars.get((Variable) s.untyped());
                if (v == null) {
                    throw new IllegalStateException("unbound variable " + s + " in " + a);
                }
                sb.append(v);
            } else {
                sb.append(symbols.objectName(s.untyped()));
            }
        }
        sb.append(')');
    }

    private static String var(Variable v, Map<Variable, String> vars, Set<String> used) {
        String n = vars.get(v);
        if (n != null) {
            return n;
        }
        String raw = v.getName();
        boolean local = raw.startsWith("!");
        if (raw.startsWith("?") || local) {
            raw = raw.substring(1);
        }
        String base = "?" + PddlNames.sanitize(raw.isEmpty() ? "v" : raw) + (local ? "_l" : "");
        n = base;
        for (int i = 2; used.contains(n); i++) {
            n = base + "_" + i;
        }
        used.add(n);
        vars.put(v, n);
        return n;
    }
}
