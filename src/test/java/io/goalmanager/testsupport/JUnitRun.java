package io.goalmanager.testsupport;

import org.junit.platform.engine.TestExecutionResult;
import org.junit.platform.launcher.Launcher;
import org.junit.platform.launcher.LauncherDiscoveryRequest;
import org.junit.platform.launcher.TestExecutionListener;
import org.junit.platform.launcher.TestIdentifier;
import org.junit.platform.launcher.core.LauncherFactory;

import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;

import static org.junit.platform.engine.discovery.DiscoverySelectors.selectClass;
import static org.junit.platform.launcher.core.LauncherDiscoveryRequestBuilder.request;

/**
 * Runs a test class with the JUnit Platform inside a test, to check what a kit's tests report:
 * which passed, which failed and with which message. The classes run this way are nested classes,
 * which Surefire does not run on its own.
 */
public final class JUnitRun {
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
        LauncherDiscoveryRequest req = request().selectors(selectClass(testClass)).build();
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
