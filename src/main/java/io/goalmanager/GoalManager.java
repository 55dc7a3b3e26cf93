package io.goalmanager;

import io.goalmanager.action.ActionStatus;
import io.goalmanager.db.ActionDatabase;
import io.goalmanager.fol.Predicate;
import io.goalmanager.goal.ExecutionType;
import io.goalmanager.goal.GoalInfo;
import io.goalmanager.goal.GoalListener;
import io.goalmanager.goal.GoalStatus;
import io.goalmanager.state.StateMachine;

import java.util.List;

/**
 * The Goal Manager: give it goals (states to reach, or action signatures), and it chooses,
 * checks and runs the actions that reach them, keeping track of the state of the world.
 *
 * <pre>{@code
 * try (GoalManager gm = GoalManagerImpl.builder().agentName("self").dbFile(path).component(robot).build()) {
 *     long id = gm.submitGoal("at(self,kitchen)");
 *     gm.joinOnGoal(id, 10_000);
 * }
 * }</pre>
 */
public interface GoalManager extends AutoCloseable {
    /** Submits a goal given as text; returns its id (ids increase in submission order). */
    long submitGoal(String goal);

    long submitGoal(Predicate goal);

    long submitGoal(String goal, ExecutionType type);

    long submitGoal(Predicate goal, ExecutionType type);

    /** UNKNOWN for an unknown id. */
    GoalStatus getGoalStatus(long goalId);

    /** The status of the goal's action; UNKNOWN for an unknown id. */
    ActionStatus getActionStatus(long goalId);

    /** Waits until the goal is terminal or the timeout passes; returns its status then. */
    GoalStatus joinOnGoal(long goalId, long timeoutMillis);

    boolean cancelGoal(long goalId);

    boolean suspendGoal(long goalId);

    boolean resumeGoal(long goalId);

    /** Every goal with id, goal, actor, statuses, fail condition and times, in submission order. */
    List<GoalInfo> getGoals();

    /** Registers a component's {@code @Action} methods; a group {@code agent:NAME} makes them that agent's. */
    void registerComponent(Object component, String... groups);

    void unregisterComponent(Object component);

    StateMachine getStateMachine();

    ActionDatabase getActionDatabase();

    void addGoalListener(GoalListener listener);

    /** Cancels every goal, waits for them, and stops every thread the Goal Manager started. */
    @Override
    void close();
}
