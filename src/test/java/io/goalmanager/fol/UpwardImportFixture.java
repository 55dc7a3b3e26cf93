package io.goalmanager.fol;

import io.goalmanager.belief.Belief;

/**
 * Not a test: a class of the bottom layer that uses a layer above it, for ArchitectureTest to show
 * that its rules catch this. Only the test sources hold it; the rules on the product ignore it.
 */
public final class UpwardImportFixture {
    private UpwardImportFixture() {
    }

    public static boolean empty(Belief b) {
        return b == null;
    }
}
