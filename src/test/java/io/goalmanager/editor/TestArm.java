package io.goalmanager.editor;

import io.goalmanager.annotations.Action;
import io.goalmanager.annotations.Condition;
import io.goalmanager.annotations.ConditionType;
import io.goalmanager.annotations.Effect;
import io.goalmanager.annotations.EffectType;
import io.goalmanager.fol.Symbol;

/** A robot arm for the editor tests: primitives with conditions and effects, nothing physical. */
public class TestArm {
    @Action
    @Effect(effects = {"gripped(?actor,?object)"}, type = EffectType.SUCCESS)
    public void grasp(Symbol object) {
        pause(60);
    }

    @Action
    @Condition(condition = {"gripped(?actor,?object)"}, type = ConditionType.PRE)
    @Effect(effects = {"not(gripped(?actor,?object))"}, type = EffectType.SUCCESS)
    public void release(Symbol object) {
        pause(40);
    }

    private static void pause(long ms) {
        try {
            Thread.sleep(ms);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
