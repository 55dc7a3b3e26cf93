package io.goalmanager.planner;

import fr.uga.pddl4j.encoding.CodedProblem;
import fr.uga.pddl4j.encoding.Encoder;
import fr.uga.pddl4j.heuristics.relaxation.Heuristic;
import fr.uga.pddl4j.parser.ErrorManager;
import fr.uga.pddl4j.parser.Message;
import fr.uga.pddl4j.parser.Parser;
import fr.uga.pddl4j.planners.statespace.hsp.HSP;
import fr.uga.pddl4j.util.BitOp;
import fr.uga.pddl4j.util.SequentialPlan;
import io.goalmanager.action.ActionConstraints;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import org.apache.logging.log4j.LogManager;
import org.apache.logging.log4j.Logger;

import java.util.ArrayList;
import java.util.List;
import java.util.Set;

/**
 * The planner on PDDL4J 3.8.3: the problem is translated to PDDL ({@link PddlTranslator}), parsed
 * and grounded by PDDL4J, ground actions a {@code -badstate} forbids are removed, and HSP (A* with
 * the FF heuristic) searches within what is left of the time bound. The plan read back is checked
 * step by step against the translated model before it is returned (PDDL4J 3.8.3 answers an
 * unreachable one-fact goal with an empty "plan"). Thread-safe: PDDL4J's encoder keeps its tables in
 * static fields, so encodings are serialised on its class; searches run in parallel.
 */
public final class Pddl4jPlanner implements Planner {
    private static final Logger LOG = LogManager.getLogger(Pddl4jPlanner.class);

    @Override
    public Plan plan(PlanningProblem problem) {
        long t0 = System.currentTimeMillis();
        long deadline = t0 + problem.timeoutMillis();
        PddlTask task;
        try {
            task = PddlTranslator.translate(problem);
        } catch (RuntimeException e) {
            LOG.warn("the planning problem could not be translated to PDDL", e);
            return new Plan(Plan.Outcome.FAILED, List.of(), List.of(), "", "", Set.of(), elapsed(t0),
                    "translation failed: " + e);
        }
        if (task.unreachable() != null) {
            return result(Plan.Outcome.NO_PLAN, List.of(), task, t0, task.unreachable());
        }
        if (Facts.holds(task.goal(), task.init())) {
            return result(Plan.Outcome.FOUND, List.of(), task, t0, null);
        }
        if (task.schemas().isEmpty()) {
            return result(Plan.Outcome.NO_PLAN, List.of(), task, t0, "no action can be used in a plan");
        }
        try {
            Parser parser = new Parser();
            parser.parseFromString(task.domain(), task.problem());
            ErrorManager errors = parser.getErrorManager();
            if (!errors.getMessages(Message.Type.PARSER_ERROR).isEmpty()
                    || !errors.getMessages(Message.Type.LEXICAL_ERROR).isEmpty()) {
                StringBuilder sb = new StringBuilder();
                for (Message m : errors.getMessages()) {
                    sb.append(m.getContent()).append("; ");
                }
                LOG.warn("PDDL4J could not read the translated problem: {}\n{}\n{}", sb, task.domain(), task.problem());
                return result(Plan.Outcome.FAILED, List.of(), task, t0, "PDDL4J could not read the translation: " + sb);
            }
            CodedProblem coded;
            // Encoder.encode works in static tables: one encoding at a time in the whole JVM
            synchronized (Encoder.class) {
                Encoder.setLogLevel(0);
                coded = Encoder.encode(parser.getDomain(), parser.getProblem());
            }
            if (!coded.isSolvable()) {
                return result(Plan.Outcome.NO_PLAN, List.of(), task, t0, "the goal is unreachable");
            }
            removeForbidden(coded, task, problem);
            long left = deadline - System.currentTimeMillis();
            if (left <= 0) {
                return result(Plan.Outcome.TIMEOUT, List.of(), task, t0, "grounding took the whole time bound");
            }
            // HSP's time-out is compared with elapsed milliseconds (its Javadoc says seconds)
            HSP hsp = new HSP((int) Math.min(Integer.MAX_VALUE, left), Heuristic.Type.FAST_FORWARD, 1.0, false, 0);
            long s0 = System.currentTimeMillis();
            SequentialPlan found = hsp.search(coded);
            if (found == null) {
                boolean timedOut = System.currentTimeMillis() - s0 >= left;
                return result(timedOut ? Plan.Outcome.TIMEOUT : Plan.Outcome.NO_PLAN, List.of(), task, t0,
                        timedOut ? "no plan found within " + problem.timeoutMillis() + " ms" : "no plan exists");
            }
            List<PlanStep> steps = decode(found.actions(), coded, task, problem.actor());
            int bad = Facts.firstFailure(steps, task.init(), task.goal());
            if (bad >= 0) {
                LOG.debug("PDDL4J's plan {} does not work in the model (step {}): taken as no plan", steps, bad);
                return result(Plan.Outcome.NO_PLAN, List.of(), task, t0, "no plan exists");
            }
            return result(Plan.Outcome.FOUND, steps, task, t0, null);
        } catch (RuntimeException | StackOverflowError | OutOfMemoryError e) {
            LOG.warn("PDDL4J failed on the translated problem", e);
            return result(Plan.Outcome.FAILED, List.of(), task, t0, "PDDL4J failed: " + e);
        }
    }

    private static long elapsed(long t0) {
        return System.currentTimeMillis() - t0;
    }

    private static Plan result(Plan.Outcome o, List<PlanStep> steps, PddlTask task, long t0, String message) {
        return new Plan(o, steps, task.notes(), task.domain(), task.problem(), task.statics(), elapsed(t0), message);
    }

    /** The ground action's schema and parameter values; null for the goal's helper action. */
    private static List<Symbol> values(BitOp op, CodedProblem coded, PddlTask task) {
        List<String> constants = coded.getConstants();
        List<Symbol> values = new ArrayList<>(op.getArity());
        for (int i = 0; i < op.getArity(); i++) {
            String name = constants.get(op.getValueOfParameter(i));
            Symbol s = task.objects().get(name);
            if (s == null) {
                throw new IllegalStateException("PDDL4J named an object the translation does not have: " + name);
            }
            values.add(s);
        }
        return values;
    }

    private static List<PlanStep> decode(List<BitOp> ops, CodedProblem coded, PddlTask task, Symbol actor) {
        List<PlanStep> steps = new ArrayList<>(ops.size());
        for (BitOp op : ops) {
            ActionSchema s = task.schemas().get(op.getName());
            if (s == null) {
                continue; // the goal's helper action
            }
            steps.add(s.ground(values(op, coded, task), actor));
        }
        return steps;
    }

    /**
     * Removes the ground actions whose bound post-conditions a {@code -badstate} forbids, as the
     * interpreter would refuse them ({@link ActionConstraints#whyForbidden}); {@code -badaction}s
     * were already left out of the domain.
     */
    private static void removeForbidden(CodedProblem coded, PddlTask task, PlanningProblem problem) {
        ActionConstraints c = problem.constraints();
        if (c == null || c.getBadStates().isEmpty()) {
            return;
        }
        coded.getOperators().removeIf(op -> {
            ActionSchema s = task.schemas().get(op.getName());
            if (s == null) {
                return false;
            }
            List<Predicate> post = new ArrayList<>();
            var b = s.bindings(values(op, coded, task), problem.actor());
            for (Predicate p : s.entry().getPostConditions()) {
                post.add(p.substitute(b));
            }
            Term why = c.whyForbidden(s.entry(), post);
            return why != null;
        });
    }
}
