package io.goalmanager.planner;

import io.goalmanager.action.ActionConstraints;
import io.goalmanager.action.ActionStatus;
import io.goalmanager.db.ActionDatabase;
import io.goalmanager.db.ActionEntry;
import io.goalmanager.execution.ActionContext;
import io.goalmanager.execution.ActionFailure;
import io.goalmanager.execution.ActionInterpreter;
import io.goalmanager.execution.CancelSignal;
import io.goalmanager.execution.ContextRecord;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;
import io.goalmanager.goal.Goal;
import io.goalmanager.goal.GoalPlan;
import io.goalmanager.goal.GoalPlanner;
import io.goalmanager.state.StateMachine;
import org.apache.logging.log4j.LogManager;
import org.apache.logging.log4j.Logger;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.function.LongFunction;

/**
 * Planning in the goal layer ({@code docs/planning.md}): plans for a state goal no single
 * permissible action reaches, runs the plan step by step through the normal action life cycle,
 * and plans again from the current state when a step fails, is forbidden, or the state changed so
 * that the rest of the plan no longer works (at most {@link PlannerSettings#maxReplans()} times).
 * Plans for the real state are coordinated ({@link PlanCoordinator}). Every plan is recorded on
 * the goal ({@link Goal#getPlans()}), as a {@code PLAN} node of its context tree (the steps are
 * its children), and on the trace logger at debug. One per Goal Manager; thread-safe.
 */
public final class PlanningGoalSolver implements GoalPlanner {
    private static final Logger TRACE = LogManager.getLogger("io.goalmanager.trace");

    private final PlannerSettings settings;
    private final Planner planner;
    private final ActionDatabase db;
    private final ActionConstraints constraints;
    private final LongFunction<Goal> goals;
    private final PlanCoordinator coordinator = new PlanCoordinator();

    /**
     * @param settings    time bound, replans, PDDL output
     * @param planner     the planner
     * @param db          the actions plans are made of
     * @param constraints {@code -badaction} / {@code -badstate}
     * @param goals       the goal of an id (to record its plans); may answer null
     */
    public PlanningGoalSolver(PlannerSettings settings, Planner planner, ActionDatabase db,
                              ActionConstraints constraints, LongFunction<Goal> goals) {
        this.settings = settings;
        this.planner = planner;
        this.db = db;
        this.constraints = constraints;
        this.goals = goals;
    }

    /** The settings it plans with. */
    public PlannerSettings getSettings() {
        return settings;
    }

    @Override
    public void achieve(ActionContext ctx, Predicate goal, Symbol actor, ActionStatus noPlanStatus) {
        List<Predicate> literals = conjuncts(goal);
        for (Predicate l : literals) {
            Predicate bad = l.isNegation() ? null : constraints.badState(l);
            if (bad != null) {
                throw new ActionFailure(ActionStatus.FAIL_FORBIDDEN, new Predicate("forbidden", bad));
            }
        }
        if (holdsNow(ctx, literals)) {
            return;
        }
        Session s = new Session(ctx, goal, literals, actor, noPlanStatus);
        try {
            s.run();
        } finally {
            coordinator.release(s.active);
        }
    }

    /** {@code and(p, and(q, r))} -> p, q, r; anything else is one literal. */
    static List<Predicate> conjuncts(Predicate goal) {
        List<Predicate> out = new ArrayList<>();
        addConjuncts(goal, out);
        return out;
    }

    private static void addConjuncts(Term t, List<Predicate> out) {
        if (t.getName().equals("and") && t.size() > 0) {
            for (Symbol a : t.getArgs()) {
                if (a instanceof Term) {
                    addConjuncts((Term) a, out);
                } else {
                    out.add(new Predicate(a.getName()));
                }
            }
        } else {
            out.add(Predicate.of(t));
        }
    }

    /**
     * Whether the goal holds now: each literal asked as a goal is (observed when it can be); when
     * literals share a variable, the facts are searched for one value that fits them all.
     */
    private static boolean holdsNow(ActionContext ctx, List<Predicate> literals) {
        ActionInterpreter interp = ctx.getInterpreter();
        if (sharesVariables(literals)) {
            return Facts.holds(literals, facts(interp.getState()));
        }
        for (Predicate l : literals) {
            if (!interp.goalHolds(ctx, l)) {
                return false;
            }
        }
        return true;
    }

    private static boolean sharesVariables(List<Predicate> literals) {
        Set<Variable> seen = new HashSet<>();
        for (Predicate l : literals) {
            for (Variable v : l.untyped().getVariables()) {
                if (!seen.add(v)) {
                    return true;
                }
            }
        }
        return false;
    }

    /** The state's ground facts, untyped. */
    static Set<Term> facts(StateMachine state) {
        Set<Term> out = new HashSet<>();
        for (Term t : state.getBelief().facts()) {
            out.add(t.untyped());
        }
        return out;
    }

    /** The actions a plan for {@code actor} may use: generic ones and the actor's own, its own first. */
    private List<ActionEntry> usable(Symbol actor) {
        List<ActionEntry> out = new ArrayList<>();
        for (ActionEntry e : db.getEntries()) {
            if (e.getAgent() != null) {
                if (e.getAgent().equals(actor.getName())) {
                    out.add(e);
                }
                continue;
            }
            ActionEntry own = db.lookup(e.getName(), e.getInputs().size(), actor.getName());
            if (own == null || own.getAgent() == null) {
                out.add(e);
            }
        }
        return out;
    }

    /** What one achieve() call does: plan, run, replan. */
    private final class Session {
        final ActionContext ctx;
        final ActionInterpreter interp;
        final Predicate goal;
        final List<Predicate> literals;
        final Symbol actor;
        final ActionStatus noPlanStatus;
        final boolean shared;
        final Goal owner;
        PlanCoordinator.Active active;
        int localNumber;

        Session(ActionContext ctx, Predicate goal, List<Predicate> literals, Symbol actor, ActionStatus noPlanStatus) {
            this.ctx = ctx;
            this.interp = ctx.getInterpreter();
            this.goal = goal;
            this.literals = literals;
            this.actor = actor;
            this.noPlanStatus = noPlanStatus;
            this.shared = !interp.isSimulation();
            this.owner = goals.apply(interp.getGoalId());
        }

        void run() {
            String reason = literals.size() > 1 ? "several facts to reach" : "no permissible action";
            ActionFailure lastFailure = null;
            for (int attempt = 0; ; attempt++) {
                Planned p = plan(reason);
                if (interp.isCancelRequested()) {
                    throw new CancelSignal(); // a search cannot be interrupted: the cancel waited for it
                }
                if (!p.plan.found()) {
                    Term why = new Predicate(p.plan.outcome() == Plan.Outcome.TIMEOUT ? "timeout" : "not",
                            new Predicate("plan", goal));
                    if (attempt == 0 || lastFailure == null) {
                        throw new ActionFailure(noPlanStatus, why);
                    }
                    throw lastFailure;
                }
                Outcome r = execute(p);
                if (r.done) {
                    return;
                }
                if (r.failure != null) {
                    lastFailure = r.failure;
                }
                reason = r.reason;
                if (attempt >= settings.maxReplans()) {
                    TRACE.debug("goal {}: giving up on {} after {} replans", interp.getGoalId(), goal, attempt);
                    if (lastFailure != null) {
                        throw lastFailure;
                    }
                    throw new ActionFailure(ActionStatus.FAIL_POSTCONDITIONS, new Predicate("not", goal));
                }
            }
        }

        // -------------------------------------------------------------- planning

        private PlanningProblem problem(List<Predicate> lits, Set<Term> facts) {
            StateMachine state = interp.getState();
            return new PlanningProblem(lits, actor, usable(actor), facts, state::query, constraints,
                    settings.timeoutMillis());
        }

        private Planned plan(String reason) {
            if (interp.isCancelRequested()) {
                throw new CancelSignal();
            }
            if (shared) {
                coordinator.planning().lock();
            }
            try {
                Set<Term> facts = facts(interp.getState());
                Plan plan = planner.plan(problem(literals, facts));
                List<PlanCoordinator.Active> waitFor = List.of();
                String conflict = null;
                if (shared && plan.found() && !plan.steps().isEmpty()) {
                    List<PlanCoordinator.Active> conflicting = new ArrayList<>();
                    for (PlanCoordinator.Active a : coordinator.before(active, interp.getGoalId())) {
                        String why = PlanCoordinator.conflict(plan.steps(), literals, a);
                        if (why != null) {
                            conflicting.add(a);
                            conflict = conflict == null ? why : conflict + "; " + why;
                        }
                    }
                    if (!conflicting.isEmpty()) {
                        plan = ordered(plan, facts, conflicting);
                        waitFor = conflicting;
                    }
                }
                if (shared && plan.found()) {
                    active = coordinator.register(active, interp.getGoalId(), literals, plan.steps());
                }
                Planned p = new Planned(plan, waitFor, number(), conflict);
                record(p, reason);
                return p;
            } finally {
                if (shared) {
                    coordinator.planning().unlock();
                }
            }
        }

        /**
         * A plan that starts where the conflicting plans stop and keeps their goals (or, when no
         * plan can, that at least starts there); the plan from the current state when neither exists.
         */
        private Plan ordered(Plan first, Set<Term> facts, List<PlanCoordinator.Active> conflicting) {
            Set<Term> projected = PlanCoordinator.project(facts, conflicting);
            List<Predicate> kept = new ArrayList<>(literals);
            for (PlanCoordinator.Active a : conflicting) {
                for (Predicate g : a.goal) {
                    if (!kept.contains(g)) {
                        kept.add(g);
                    }
                }
            }
            Plan p = planner.plan(problem(kept, projected));
            if (p.found()) {
                return p;
            }
            TRACE.debug("goal {}: no plan for {} keeps the goals of the plans it conflicts with", interp.getGoalId(), goal);
            p = planner.plan(problem(literals, projected));
            return p.found() ? p : first;
        }

        private int number() {
            if (owner != null) {
                return owner.getPlans().size() + 1;
            }
            return ++localNumber;
        }

        private void record(Planned p, String reason) {
            Plan plan = p.plan;
            List<String> steps = new ArrayList<>(plan.steps().size());
            for (PlanStep s : plan.steps()) {
                steps.add(s.text());
            }
            List<Long> after = new ArrayList<>();
            for (PlanCoordinator.Active a : p.waitFor) {
                after.add(a.goalId);
            }
            String why = p.conflict == null ? reason : reason + "; ordered after goal(s) " + after + ": " + p.conflict;
            if (owner != null) {
                owner.recordPlan(new GoalPlan(p.number, goal.toString(), plan.outcome().name(), steps, why, after,
                        plan.millis(), System.currentTimeMillis()));
            }
            if (TRACE.isDebugEnabled()) {
                TRACE.debug("goal {} plan {} for {} ({}): {} in {} ms{}", interp.getGoalId(), p.number, goal, why,
                        plan.outcome(), plan.millis(), plan.found() ? ": " + String.join(", ", steps)
                                : plan.message() == null ? "" : ": " + plan.message());
                for (String n : plan.notes()) {
                    TRACE.debug("goal {} plan {}: {}", interp.getGoalId(), p.number, n);
                }
            }
            if (!plan.found()) {
                ActionContext node = interp.openScope(ctx, ContextRecord.Kind.PLAN,
                        "plan " + p.number + " for " + goal + ": " + plan.outcome()
                                // a planner that failed says why (PDDL4J missing, a translation it could not read)
                                + (plan.outcome() == Plan.Outcome.FAILED && plan.message() != null
                                        ? " (" + plan.message() + ")" : ""));
                interp.closeScope(node, noPlanStatus, new Predicate(
                        plan.outcome() == Plan.Outcome.TIMEOUT ? "timeout" : "not", new Predicate("plan", goal)));
            }
            writeOut(p);
        }

        private void writeOut(Planned p) {
            Path dir = settings.outDir();
            if (dir == null || p.plan.domain().isEmpty()) {
                return;
            }
            String base = "goal-" + interp.getGoalId() + "-plan-" + p.number;
            try {
                Files.createDirectories(dir);
                Files.writeString(dir.resolve(base + "-domain.pddl"), p.plan.domain());
                Files.writeString(dir.resolve(base + "-problem.pddl"), p.plan.problem());
            } catch (IOException e) {
                TRACE.warn("goal {}: cannot write the PDDL of plan {} to {}: {}", interp.getGoalId(), p.number, dir,
                        e.getMessage());
            }
        }

        // -------------------------------------------------------------- running

        private Outcome execute(Planned p) {
            List<PlanStep> steps = p.plan.steps();
            List<String> texts = new ArrayList<>();
            for (PlanStep s : steps) {
                texts.add(s.text());
            }
            ActionContext scope = interp.openScope(ctx, ContextRecord.Kind.PLAN,
                    "plan " + p.number + " for " + goal + ": " + (texts.isEmpty() ? "(no steps)" : String.join(", ", texts)));
            try {
                awaitEnd(scope, p.waitFor);
                for (int i = 0; i < steps.size(); i++) {
                    PlanStep st = steps.get(i);
                    Set<Term> now = facts(interp.getState());
                    now.addAll(p.plan.statics());
                    int bad = Facts.firstFailure(steps.subList(i, steps.size()), now, literals);
                    if (bad >= 0) {
                        if (holdsNow(ctx, literals)) {
                            interp.closeScope(scope, ActionStatus.SUCCESS, null);
                            return Outcome.DONE;
                        }
                        String what = bad == steps.size() - i ? "the rest of the plan no longer reaches " + goal
                                : "step " + (i + bad + 1) + " " + steps.get(i + bad).text() + " can no longer run";
                        interp.closeScope(scope, ActionStatus.FAIL_PRECONDITIONS, new Predicate("changed",
                                new Predicate("state")));
                        return Outcome.replan("the state changed before step " + (i + 1) + ": " + what, null);
                    }
                    Term forbidden = interp.whyForbidden(scope, st.entry(), st.argValues(), st.actor());
                    if (forbidden != null) {
                        ActionFailure f = new ActionFailure(ActionStatus.FAIL_FORBIDDEN, forbidden);
                        interp.closeScope(scope, f.getStatus(), forbidden);
                        return Outcome.replan("step " + (i + 1) + " " + st.text() + " is forbidden: " + forbidden, f);
                    }
                    try {
                        interp.runAction(scope, st.entry(), st.argValues(), st.actor());
                    } catch (ActionFailure f) {
                        interp.closeScope(scope, f.getStatus(), f.getCondition());
                        return Outcome.replan("step " + (i + 1) + " " + st.text() + " failed: " + f.getStatus()
                                + (f.getCondition() == null ? "" : " " + f.getCondition()), f);
                    }
                    if (active != null) {
                        coordinator.advance(active, i + 1);
                    }
                }
                if (holdsNow(ctx, literals)) {
                    interp.closeScope(scope, ActionStatus.SUCCESS, null);
                    return Outcome.DONE;
                }
                interp.closeScope(scope, ActionStatus.FAIL_POSTCONDITIONS, new Predicate("not", goal));
                return Outcome.replan(goal + " does not hold after the plan", null);
            } catch (CancelSignal c) {
                interp.closeScope(scope, ActionStatus.CANCEL, null);
                throw c;
            } catch (RuntimeException e) {
                interp.closeScope(scope, ActionStatus.FAIL, null);
                throw e;
            }
        }

        /** Waits (cancellably) until the plans this one was ordered after have ended, or the wait bound. */
        private void awaitEnd(ActionContext scope, List<PlanCoordinator.Active> before) {
            if (before.isEmpty()) {
                return;
            }
            long deadline = System.currentTimeMillis() + settings.conflictWaitMillis();
            for (PlanCoordinator.Active a : before) {
                while (!a.ended() && System.currentTimeMillis() < deadline) {
                    scope.sleep(10);
                }
                if (!a.ended()) {
                    TRACE.debug("goal {}: stopped waiting for goal {}'s plan after {} ms", interp.getGoalId(), a.goalId,
                            settings.conflictWaitMillis());
                    return;
                }
            }
        }
    }

    /** A plan made for a session, with the plans it must wait for. */
    private record Planned(Plan plan, List<PlanCoordinator.Active> waitFor, int number, String conflict) {
    }

    /** How running a plan ended. */
    private record Outcome(boolean done, String reason, ActionFailure failure) {
        static final Outcome DONE = new Outcome(true, null, null);

        static Outcome replan(String reason, ActionFailure failure) {
            return new Outcome(false, reason, failure);
        }
    }
}
