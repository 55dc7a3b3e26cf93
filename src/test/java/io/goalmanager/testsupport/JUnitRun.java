package io.goalmanager.testsupport;

import org.junit.jupiter.api.extension.ConditionEvaluationResult;
import org.junit.jupiter.api.extension.ExecutionCondition;
import org.junit.jupiter.api.extension.ExtendWith;
import org.junit.jupiter.api.extension.ExtensionContext;
import org.junit.platform.engine.TestExecutionResult;
import org.junit.platform.launcher.Launcher;
import org.junit.platform.launcher.LauncherDiscoveryRequest;
import org.junit.platform.launcher.TestExecutionListener;
import org.junit.platform.launcher.TestIdentifier;
import org.junit.platform.launcher.core.LauncherFactory;

import java.lang.annotation.ElementType;
import java.lang.annotation.Retention;
import java.lang.annotation.RetentionPolicy;
import java.lang.annotation.Target;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;

import static org.junit.platform.engine.discovery.DiscoverySelectors.selectClass;
import static org.junit.platform.launcher.core.LauncherDiscoveryRequestBuilder.request;

/**
 * Runs a test class with the JUnit Platform inside a test, to check what a kit's tests report:
 * which passed, which failed and with which message. The classes run this way are nested classes,
 * marked {@link Only}, so that neither Surefire nor a {@code -Dtest=} pattern runs them on their own.
 */
public final class JUnitRun {
    private static final String KEY = "io.goalmanager.testsupport.JUnitRun";

    /** The class runs inside {@link #run(Class)} only (it fails on purpose): elsewhere it is skipped. */
    @Target(ElementType.TYPE)
    @Retention(RetentionPolicy.RUNTIME)
    @ExtendWith(OnlyCondition.class)
    public @interface Only {
    }

    /** Enables {@link Only} classes inside {@link #run(Class)}. */
    public static final class OnlyCondition implements ExecutionCondition {
        @Override
        public ConditionEvaluationResult evaluateExecutionCondition(ExtensionContext context) {
            return context.getConfigurationParameter(KEY).isPresent()
                    ? ConditionEvaluationResult.enabled("run by JUnitRun")
                    : ConditionEvaluationResult.disabled("runs inside JUnitRun only (some of its tests fail on purpose)");
        }
    }

    /** How one test (a method or a dynamic test) ended. */
    public record Result(String displayName, String path, TestExecutionResult.Status status, Throwable error) {
        public boolean passed() {
            return status == TestExecutionResult.Status.SUCCESSFUL;
        }

        public String message() {
            return error == null ? "" : String.valueOf(error.getMessage());
        }

        @Override
        public String toString() {
            return path + " " + status + (error == null ? "" : ": " + error);
        }
    }

    private JUnitRun() {
    }

    /** Every test of the class and every container that failed, in the order they ended. */
    public static List<Result> run(Class<?> testClass) {
        LauncherDiscoveryRequest req = request().selectors(selectClass(testClass)).configurationParameter(KEY, "true").build();
        Launcher launcher = LauncherFactory.create();
        List<Result> out = new CopyOnWriteArrayList<>();
        launcher.execute(req, new TestExecutionListener() {
            private org.junit.platform.launcher.TestPlan plan;

            @Override
            public void testPlanExecutionStarted(org.junit.platform.launcher.TestPlan testPlan) {
                plan = testPlan;
            }

            @Override
            public void executionFinished(TestIdentifier id, TestExecutionResult result) {
                // tests, and containers that failed on their own (a factory that threw, a failed @BeforeAll)
                if (id.isTest() || result.getStatus() != TestExecutionResult.Status.SUCCESSFUL) {
                    out.add(new Result(id.getDisplayName(), path(id), result.getStatus(), result.getThrowable().orElse(null)));
                }
            }

            private String path(TestIdentifier id) {
                StringBuilder sb = new StringBuilder(id.getDisplayName());
                TestIdentifier p = plan.getParent(id).orElse(null);
                // up to the test class, which is left out (as are the engine and the class)
                while (p != null && plan.getParent(p).flatMap(TestIdentifier::getParentId).isPresent()) {
                    sb.insert(0, p.getDisplayName() + " / ");
                    p = plan.getParent(p).orElse(null);
                }
                return sb.toString();
            }
        });
        return out;
    }
}
