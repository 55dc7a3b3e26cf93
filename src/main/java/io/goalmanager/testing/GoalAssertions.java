package io.goalmanager.testing;

/**
 * Entry point of the goal assertions:
 *
 * <pre>{@code
 * import static io.goalmanager.testing.GoalAssertions.assertThat;
 *
 * assertThat(gm.run("holding(self,mug)")).succeeded().believes("holding(self,mug)");
 * assertThat(gm.run("holding(self,cup)")).failedWith(FAIL_PRECONDITIONS).failCondition("not(on(table,cup))");
 * }</pre>
 *
 * <p>A failed assertion throws an {@link AssertionError} whose message is the goal's
 * {@link GoalRun#report() report}: its context tree and its {@code op:log} lines. The assertions
 * need no test framework; static imports of AssertJ's {@code assertThat} can stand beside this one.
 */
public final class GoalAssertions {
    private GoalAssertions() {
    }

    /** Assertions on how a goal went. */
    public static GoalRunAssert assertThat(GoalRun run) {
        if (run == null) {
            throw new AssertionError("expected a goal run, but it was null");
        }
        return new GoalRunAssert(run);
    }
}
