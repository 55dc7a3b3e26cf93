package io.goalmanager.goal;

import io.goalmanager.action.ActionConstraints;
import io.goalmanager.action.ActionStatus;
import io.goalmanager.asl.ast.Role;
import io.goalmanager.belief.BeliefException;
import io.goalmanager.db.ActionDatabase;
import io.goalmanager.db.ActionEntry;
import io.goalmanager.execution.ActionContext;
import io.goalmanager.execution.ActionFailure;
import io.goalmanager.execution.ActionInterpreter;
import io.goalmanager.execution.GoalSolver;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Unifier;
import io.goalmanager.fol.Variable;
import io.goalmanager.selector.ActionSelector;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;

/**
 * How a goal is reached ({@code docs/semantics.md#goal-forms}, {@code #state-goals}): an action signature is called;
 * a state that already holds succeeds at once; otherwise the candidates whose post-conditions
 * unify with it are filtered (forbidden, pre-conditions) and the Action Selector picks one, after
 * which the state must hold. Used for submitted goals and for {@code goal:} steps alike. With a
 * {@link GoalPlanner}, a state no permissible action reaches now, and a conjunction
 * {@code and(p, q, ...)}, are planned for; when no plan exists the statuses stay as without one.
 */
public final class GoalResolver implements GoalSolver {
    private final ActionDatabase db;
    private final ActionConstraints constraints;
    private volatile ActionSelector selector;
    private volatile GoalPlanner planner;

    public GoalResolver(ActionDatabase db, ActionConstraints constraints, ActionSelector selector) {
        this.db = db;
        this.constraints = constraints;
        this.selector = selector;
    }

    public void setSelector(ActionSelector selector) {
        this.selector = selector;
    }

    public ActionSelector getSelector() {
        return selector;
    }

    /** Plans for goals no single permissible action reaches; null (the default) plans nothing. */
    public void setPlanner(GoalPlanner planner) {
        this.planner = planner;
    }

    /** The planning hook, or null. */
    public GoalPlanner getPlanner() {
        return planner;
    }

    /**
     * An action call a goal stands for: the entry, its actor and its input values, found when the
     * Action Database was at {@code version}.
     */
    public record Signature(ActionEntry entry, Symbol actor, Object[] args, long version) {
    }

    /**
     * The action named like {@code goal} whose inputs fit its arguments, with the actor as first
     * argument ({@code walkForward(self)}) or without it ({@code walkForward()}, the given actor);
     * null when {@code goal} is a state.
     */
    public Signature signatureOf(Predicate goal, Symbol actor) {
        long version = db.getVersion();
        List<Symbol> args = goal.getArgs();
        if (!args.isEmpty() && !args.get(0).isVariable() && !(args.get(0) instanceof Term)) {
            Symbol who = args.get(0);
            ActionEntry e = db.lookup(goal.getName(), args.size() - 1, who.getName());
            if (e != null) {
                Object[] rest = new Object[args.size() - 1]; // the arguments after the actor, no sublist between
                for (int i = 0; i < rest.length; i++) {
                    rest[i] = args.get(i + 1);
                }
                return new Signature(e, who, rest, version);
            }
        }
        ActionEntry e = db.lookup(goal.getName(), args.size(), actor.getName());
        return e == null ? null : new Signature(e, actor, args.toArray(), version);
    }

    @Override
    public void achieve(ActionContext ctx, Predicate goal, Symbol actor) {
        ActionInterpreter interp = ctx.getInterpreter();
        // goal(actor, state) and obs(actor, state)
        Predicate state = stateOf(goal);
        if (state != null) {
            Symbol who = goal.get(0).isVariable() ? actor : goal.get(0);
            if (goal.getName().equals("obs")) {
                if (!holds(interp, ctx, state)) {
                    throw new ActionFailure(ActionStatus.FAIL_POSTCONDITIONS, new Predicate("not", state));
                }
                return;
            }
            achieve(ctx, state, who);
            return;
        }
        Signature sig = signatureOf(goal, actor);
        if (sig != null) {
            interp.runAction(ctx, sig.entry(), sig.args(), sig.actor());
            return;
        }
        achieveState(ctx, goal, actor);
    }

    private void achieveState(ActionContext ctx, Predicate goal, Symbol actor) {
        ActionInterpreter interp = ctx.getInterpreter();
        Predicate bad = constraints.badState(goal);
        if (bad != null && !goal.isNegation()) {
            throw new ActionFailure(ActionStatus.FAIL_FORBIDDEN, new Predicate("forbidden", bad));
        }
        if (holds(interp, ctx, goal)) {
            return;
        }
        List<ActionDatabase.Candidate> candidates = db.candidatesFor(goal);
        if (candidates.isEmpty()) {
            // a single fact no action names in its effects is out of a plan's reach too (a plan's
            // last step must make it hold), so only a conjunction is worth planning for
            GoalPlanner p = planner;
            if (p != null && goal.getName().equals("and") && goal.size() > 0) {
                p.achieve(ctx, goal, actor, ActionStatus.FAIL_NOTFOUND);
                return;
            }
            throw new ActionFailure(ActionStatus.FAIL_NOTFOUND, new Predicate("not",
                    new Predicate("found", new Predicate("actionFor", goal))));
        }
        List<ActionDatabase.Candidate> permissible = new ArrayList<>();
        List<Object[]> permissibleArgs = new ArrayList<>();
        List<Symbol> permissibleActors = new ArrayList<>();
        Term forbidden = null;
        int notForbidden = 0;
        int eligible = 0;
        for (ActionDatabase.Candidate c : candidates) {
            ActionEntry e = c.entry();
            Symbol who = actorOf(c.bindings(), actor);
            if (e.getAgent() != null && !e.getAgent().equals(who.getName())) {
                continue; // another agent's primitive: not a candidate for this actor
            }
            eligible++;
            Object[] args = argsOf(e, c.bindings());
            if (args == null) {
                continue; // a required input the goal does not determine
            }
            ActionFailure problem = interp.checkCandidate(ctx, e, args, who);
            if (problem != null && problem.getStatus() == ActionStatus.FAIL_FORBIDDEN) {
                if (forbidden == null) {
                    forbidden = problem.getCondition();
                }
                continue;
            }
            notForbidden++;
            if (problem != null) {
                continue; // its conditions do not hold now
            }
            permissible.add(c);
            permissibleArgs.add(args);
            permissibleActors.add(who);
        }
        if (permissible.isEmpty()) {
            if (eligible == 0) {
                throw new ActionFailure(ActionStatus.FAIL_NOTFOUND, new Predicate("not",
                        new Predicate("found", new Predicate("actionFor", goal))));
            }
            if (notForbidden == 0 && forbidden != null) {
                // every action that could make the goal hold last is forbidden: no plan can either
                throw new ActionFailure(ActionStatus.FAIL_FORBIDDEN, forbidden);
            }
            GoalPlanner p = planner;
            if (p != null) {
                p.achieve(ctx, goal, actor, ActionStatus.FAIL_PRECONDITIONS);
                return;
            }
            throw new ActionFailure(ActionStatus.FAIL_PRECONDITIONS, new Predicate("not",
                    new Predicate("permissible", new Predicate("actionFor", goal))));
        }
        ActionDatabase.Candidate chosen = selector.select(goal, List.copyOf(permissible), interp.getState());
        int i = chosen == null ? -1 : permissible.indexOf(chosen);
        if (i < 0) {
            throw new ActionFailure(ActionStatus.FAIL_FORBIDDEN, new Predicate("not",
                    new Predicate("selected", new Predicate("actionFor", goal))));
        }
        interp.runAction(ctx, chosen.entry(), permissibleArgs.get(i), permissibleActors.get(i));
        if (!holds(interp, ctx, goal)) {
            throw new ActionFailure(ActionStatus.FAIL_POSTCONDITIONS, new Predicate("not", goal));
        }
    }

    /**
     * Whether a state goal holds now. A check the belief refuses (a goal such as {@code halt} or
     * {@code load_library(...)}, a query past its bounds) fails this goal with the belief's
     * message, like an exception in a primitive; it is bad input, not an internal error.
     */
    private static boolean holds(ActionInterpreter interp, ActionContext ctx, Predicate goal) {
        try {
            return interp.goalHolds(ctx, goal);
        } catch (BeliefException e) {
            throw new ActionFailure(ActionStatus.FAIL, new Predicate("exception",
                    new Symbol(BeliefException.class.getName()), new Symbol(String.valueOf(e.getMessage()))));
        }
    }

    /**
     * The state of a {@code goal(actor,state)} or {@code obs(actor,state)} goal, or null for other
     * goals; a bare name ({@code goal(self,lightsOn)}) is the nullary predicate {@code lightsOn()}.
     */
    static Predicate stateOf(Predicate goal) {
        if (!(goal.getName().equals("goal") || goal.getName().equals("obs")) || goal.size() != 2) {
            return null;
        }
        Symbol s = goal.get(1);
        if (s instanceof Term) {
            return Predicate.of((Term) s);
        }
        if (s.isVariable() || s.isNumber()) {
            return null;
        }
        return new Predicate(s.getName());
    }

    private static Symbol actorOf(Map<Variable, Symbol> b, Symbol actor) {
        Symbol s = Unifier.resolve(new Variable("?actor"), b);
        return s.isVariable() ? actor : s;
    }

    /** Input values from the unifier; null when a required input stays unknown. */
    private static Object[] argsOf(ActionEntry e, Map<Variable, Symbol> b) {
        List<Role> roles = e.getInputs();
        List<Object> out = new ArrayList<>(roles.size());
        for (Role r : roles) {
            Symbol v = Unifier.resolve(new Variable(r.name(), r.semanticType()), b);
            if (v.isVariable()) {
                v = Unifier.resolve(new Variable(r.name()), b);
            }
            if (v.isVariable()) {
                if (r.hasDefault()) {
                    break; // this and the rest take their defaults
                }
                out.add(null); // left for the action's conditions to bind
                continue;
            }
            out.add(v);
        }
        return out.toArray();
    }
}
