package io.goalmanager.db;

import io.goalmanager.goal.Goal;

/**
 * Not a test: the Action Database layer reaching up into the goal layer (which uses the database,
 * so this also closes a package cycle), for ArchitectureTest to show that its rules catch it.
 */
public final class ForbiddenImportFixture {
    private ForbiddenImportFixture() {
    }

    public static long id(Goal g) {
        return g.getId();
    }
}
