package io.goalmanager.testing;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.state.StateMachine;
import org.junit.jupiter.api.extension.AfterAllCallback;
import org.junit.jupiter.api.extension.AfterEachCallback;
import org.junit.jupiter.api.extension.BeforeAllCallback;
import org.junit.jupiter.api.extension.BeforeEachCallback;
import org.junit.jupiter.api.extension.ExtensionContext;
import org.junit.jupiter.api.extension.ParameterContext;
import org.junit.jupiter.api.extension.ParameterResolver;

import java.time.Duration;
import java.util.List;
import java.util.Objects;

/**
 * A JUnit 5 extension that gives each test a fresh {@link TestGoalManager} and closes it after
 * the test, whatever happened:
 *
 * <pre>{@code
 * class PickUpTest {
 *     @RegisterExtension
 *     final GoalManagerExtension gm = new GoalManagerExtension(TestGoalManager.builder()
 *             .scriptResource("asl/robot.asl")
 *             .component(Robot::new));
 *
 *     @Test
 *     void picksUpTheMug() {
 *         assertThat(gm.run("holding(self,mug)")).succeeded();
 *     }
 * }
 * }</pre>
 *
 * <p>Registered on an instance field, it builds a Goal Manager before each test and closes it
 * after. Registered on a {@code static} field, it builds one before all tests of the class and
 * closes it after them (the tests then share its state). A test method or constructor may also take
 * a {@link TestGoalManager} parameter.
 */
public final class GoalManagerExtension implements BeforeAllCallback, BeforeEachCallback, AfterEachCallback,
        AfterAllCallback, ParameterResolver {
    private final TestGoalManager.Builder setup;
    private volatile TestGoalManager current;
    private volatile boolean perClass;

    /** An extension whose Goal Managers {@code setup} builds. */
    public GoalManagerExtension(TestGoalManager.Builder setup) {
        this.setup = Objects.requireNonNull(setup, "setup");
    }

    @Override
    public void beforeAll(ExtensionContext context) {
        perClass = true;
        current = setup.build();
    }

    @Override
    public void beforeEach(ExtensionContext context) {
        if (!perClass) {
            current = setup.build();
        }
    }

    @Override
    public void afterEach(ExtensionContext context) {
        if (!perClass) {
            closeCurrent();
        }
    }

    @Override
    public void afterAll(ExtensionContext context) {
        closeCurrent();
    }

    private void closeCurrent() {
        TestGoalManager t = current;
        current = null;
        if (t != null) {
            t.close();
        }
    }

    @Override
    public boolean supportsParameter(ParameterContext parameter, ExtensionContext context) {
        return parameter.getParameter().getType() == TestGoalManager.class;
    }

    @Override
    public Object resolveParameter(ParameterContext parameter, ExtensionContext context) {
        return get();
    }

    /**
     * The current test's Goal Manager.
     *
     * @throws IllegalStateException outside a test (before the extension ran, or after it closed)
     */
    public TestGoalManager get() {
        TestGoalManager t = current;
        if (t == null) {
            throw new IllegalStateException("no Goal Manager now: the extension builds one for each test; register it "
                    + "with @RegisterExtension and use it inside test methods");
        }
        return t;
    }

    /** {@link TestGoalManager#run(String)} on the current Goal Manager. */
    public GoalRun run(String goal) {
        return get().run(goal);
    }

    /** {@link TestGoalManager#run(String, Duration)} on the current Goal Manager. */
    public GoalRun run(String goal, Duration timeout) {
        return get().run(goal, timeout);
    }

    /** {@link TestGoalManager#simulate(String)} on the current Goal Manager. */
    public GoalRun simulate(String goal) {
        return get().simulate(goal);
    }

    /** {@link TestGoalManager#submit(String)} on the current Goal Manager. */
    public long submit(String goal) {
        return get().submit(goal);
    }

    /** {@link TestGoalManager#await(long)} on the current Goal Manager. */
    public GoalRun await(long goalId) {
        return get().await(goalId);
    }

    /** {@link TestGoalManager#believes(String)} on the current Goal Manager. */
    public boolean believes(String query) {
        return get().believes(query);
    }

    /** The current state machine. */
    public StateMachine state() {
        return get().state();
    }

    /** The current Goal Manager itself. */
    public GoalManagerImpl goalManager() {
        return get().goalManager();
    }

    /** Every {@code op:log} line of the current Goal Manager. */
    public List<LogLine> logs() {
        return get().logs();
    }
}
