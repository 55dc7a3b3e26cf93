package edu.tufts.hrilab.action.operators;

import io.goalmanager.fol.Symbol;

/**
 * A stand-in, written for this project's tests, for the static methods DIARC's ASL test scripts
 * call from its test class of this name: a user's class on the class path.
 */
public final class MiscJavaMethods {
    private MiscJavaMethods() {
    }

    public static boolean getTrueStaticNoArgs() {
        return true;
    }

    public static boolean getFalseStaticNoArgs() {
        return false;
    }

    public static boolean getTrueStaticWithArgs(Symbol arg) {
        return true;
    }

    public static boolean getFalseStaticWithArgs(Symbol arg) {
        return false;
    }
}
