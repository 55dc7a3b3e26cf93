package com.example.robot;

import io.goalmanager.annotations.Action;
import io.goalmanager.fol.Symbol;

import java.util.Set;

/** The robot's gripper: grasps what it is given, except things too slippery to hold. */
public class Gripper {
    private final Set<String> slippery;

    public Gripper(String... slippery) {
        this.slippery = Set.of(slippery);
    }

    @Action
    public void grasp(Symbol thing) {
        if (slippery.contains(thing.getName())) {
            throw new IllegalStateException(thing + " slipped");
        }
    }
}
