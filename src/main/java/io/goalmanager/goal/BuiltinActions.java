package io.goalmanager.goal;

import io.goalmanager.annotations.Action;
import io.goalmanager.db.CallContext;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;
import io.goalmanager.state.ChangeCause;

import java.util.List;
import java.util.Map;

/**
 * Actions every Goal Manager offers its scripts (as DIARC's does): reading and changing the
 * belief of the goal's state, and submitting and watching other goals. The belief actions act on
 * the calling goal's state, so they work in simulations too.
 *
 * <pre>
 * act:assertBelief(door(open));   !ok = act:querySupport(at(?actor, kitchen));
 * act:assertRule(!head, !bodyList);
 * !answers = act:queryBelief(at(X, Y));   !id = act:submitGoal(at(robot2, hallway));
 * </pre>
 */
public final class BuiltinActions {
    private final BasicGoalManager goals;

    public BuiltinActions(BasicGoalManager goals) {
        this.goals = goals;
    }

    /** Adds a fact to the goal's state. */
    @Action
    public void assertBelief(CallContext ctx, Term fact) {
        ctx.getState().assertFact(fact, new ChangeCause(ctx.getGoalId(), "assertBelief(" + fact + ")"));
    }

    /** Removes a fact (with variables: every matching fact). */
    @Action
    public void retractBelief(CallContext ctx, Term fact) {
        ctx.getState().retractFact(fact, new ChangeCause(ctx.getGoalId(), "retractBelief(" + fact + ")"));
    }

    /**
     * Adds the rule {@code head :- body1, body2, ...} to the goal's state (DIARC's belief offers the
     * same action): {@code act:assertRule(!head, !body)} with a list of terms. An empty body adds the
     * head as a fact.
     */
    @Action
    public void assertRule(CallContext ctx, Term head, List<Term> body) {
        if (body == null || body.isEmpty()) {
            assertBelief(ctx, head);
            return;
        }
        List<Term> goals = new java.util.ArrayList<>(body);
        Term conjunction = goals.get(goals.size() - 1);
        for (int i = goals.size() - 2; i >= 0; i--) {
            conjunction = new Predicate(",", goals.get(i), conjunction);
        }
        Predicate clause = new Predicate(":-", head, conjunction);
        if (clause.isGround()) {
            // the belief keeps a ground term as a fact, even a ":-" one; a goal that always holds
            // and has a variable (V = V) makes it the rule it is
            Variable v = new Variable("V");
            clause = new Predicate(":-", head, new Predicate(",", conjunction, new Predicate("=", v, v)));
        }
        ctx.getState().assertFact(clause, new ChangeCause(ctx.getGoalId(), "assertRule(" + head + ")"));
    }

    /** True when the query holds in the goal's state. */
    @Action
    public boolean querySupport(CallContext ctx, Term query) {
        return ctx.getState().holds(query);
    }

    /** Every solution of the query: a list of bindings of its variables. */
    @Action
    public List<Map<Variable, Symbol>> queryBelief(CallContext ctx, Term query) {
        return ctx.getState().query(query);
    }

    /**
     * Submits another goal; returns its id. A simulated caller's goal is simulated too, on the
     * caller's own simulated state (it sees what the caller did so far, and the caller what it does).
     */
    @Action
    public long submitGoal(CallContext ctx, Predicate goal) {
        return ctx.isSimulation() ? goals.submitWithin(goal, ctx.getState()) : goals.submit(goal, ExecutionType.ACT);
    }

    // The goal actions below take the call's context only to run in simulations too (on the goal's
    // thread): watching goals changes nothing, and a simulation steers only simulated goals.

    /** Waits until the goal ends or the timeout (ms) passes; its status then. */
    @Action
    public GoalStatus joinOnGoal(CallContext ctx, long goalId, long timeoutMillis) {
        return goals.join(goalId, timeoutMillis);
    }

    /** Cancels the goal; false when unknown or ended, or when a simulation names a goal that acts. */
    @Action
    public boolean cancelGoal(CallContext ctx, long goalId) {
        return steerable(ctx, goalId) && goals.cancel(goalId);
    }

    /** Suspends the goal; false as {@link #cancelGoal} says. */
    @Action
    public boolean suspendGoal(CallContext ctx, long goalId) {
        return steerable(ctx, goalId) && goals.suspend(goalId);
    }

    /** Resumes the suspended goal; false as {@link #cancelGoal} says. */
    @Action
    public boolean resumeGoal(CallContext ctx, long goalId) {
        return steerable(ctx, goalId) && goals.resume(goalId);
    }

    @Action
    public GoalStatus getGoalStatus(CallContext ctx, long goalId) {
        return goals.getGoalStatus(goalId);
    }

    @Action
    public io.goalmanager.action.ActionStatus getActionStatus(CallContext ctx, long goalId) {
        return goals.getActionStatus(goalId);
    }

    /** The fail condition of an ended goal, or null. */
    @Action
    public Term getGoalFailCondition(CallContext ctx, long goalId) {
        Goal g = goals.getGoal(goalId);
        return g == null ? null : g.getFailCondition();
    }

    /** A simulation steers only simulated goals: what it does must not reach the real world. */
    private boolean steerable(CallContext ctx, long goalId) {
        if (!ctx.isSimulation()) {
            return true;
        }
        Goal g = goals.getGoal(goalId);
        return g != null && g.getType() == ExecutionType.SIMULATE;
    }
}
