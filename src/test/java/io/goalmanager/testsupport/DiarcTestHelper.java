package io.goalmanager.testsupport;

import io.goalmanager.annotations.Action;
import io.goalmanager.fol.Justification;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;

import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;

/**
 * A component with the primitive names DIARC's own ASL test suite calls (the helper of its
 * ActionScriptsComponentTest), written here for running that suite's goals: the {@code tsc*}
 * primitives, boolean and {@link Justification} results, and a string cache the {@code finally}
 * test writes to. Every call is recorded (and printed, so that a run of {@code bin/goal-manager
 * -once} with {@code -Ddiarc.helper.print=true} shows it).
 */
public class DiarcTestHelper {
    /** What {@link #cacheTestString} was given, in order. */
    public final List<String> testStrings = new CopyOnWriteArrayList<>();
    /** Every call as {@code name(args)}. */
    public final List<String> calls = new CopyOnWriteArrayList<>();

    private void called(String call) {
        calls.add(call);
        if (Boolean.getBoolean("diarc.helper.print")) {
            System.out.println("DiarcTestHelper " + call); // for runs of bin/goal-manager
        }
    }

    @Action
    public void cacheTestString(String testString) {
        testStrings.add(testString);
        called("cacheTestString(" + testString + ")");
    }

    @Action
    public void tsc1() {
        called("tsc1()");
    }

    @Action
    public void tsc2(Symbol arg) {
        called("tsc2(" + arg + ")");
    }

    /** Called with both arguments by {@code tsc:tsc3(?actor, !arg)}: the first is not the implicit actor. */
    @Action
    public void tsc3(Symbol actor, Symbol arg) {
        called("tsc3(" + actor + "," + arg + ")");
    }

    @Action
    public Justification tsc4() {
        called("tsc4()");
        return new Justification(true, new Predicate("succeeded", new Symbol("tsc4")));
    }

    @Action
    public boolean tsc_bool_true() {
        called("tsc_bool_true()");
        return true;
    }

    @Action
    public boolean tsc_bool_false() {
        called("tsc_bool_false()");
        return false;
    }

    @Action
    public Justification tsc_justification_true() {
        called("tsc_justification_true()");
        return new Justification(true);
    }

    @Action
    public Justification tsc_justification_false() {
        called("tsc_justification_false()");
        return new Justification(false);
    }

    @Action
    public boolean act_bool_true() {
        called("act_bool_true()");
        return true;
    }

    @Action
    public boolean act_bool_false() {
        called("act_bool_false()");
        return false;
    }

    @Action
    public Justification act_justification_true() {
        called("act_justification_true()");
        return new Justification(true);
    }

    @Action
    public Justification act_justification_false() {
        called("act_justification_false()");
        return new Justification(false);
    }
}
