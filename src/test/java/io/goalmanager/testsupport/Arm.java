package io.goalmanager.testsupport;

import io.goalmanager.annotations.Action;
import io.goalmanager.annotations.Effect;
import io.goalmanager.annotations.EffectType;

import java.util.List;

/** A component that says who it is: registered generically or for one agent ({@code agent:NAME}). */
public class Arm {
    private final String name;
    private final List<String> record;

    /** @param record where every call is written as {@code NAME:call} */
    public Arm(String name, List<String> record) {
        this.name = name;
        this.record = record;
    }

    @Action
    @Effect(effects = {"waved(?actor)"}, type = EffectType.SUCCESS)
    public void wave(String actor) {
        record.add(name + ":wave(" + actor + ")");
    }

    @Action
    public String whoAmI() {
        record.add(name + ":whoAmI");
        return name;
    }
}
