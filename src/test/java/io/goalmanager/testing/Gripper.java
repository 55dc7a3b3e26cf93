package io.goalmanager.testing;

import io.goalmanager.annotations.Action;
import io.goalmanager.fol.Symbol;

import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;

/** The kit tests' component: grasps things (a glass slips) and can hang until interrupted. */
public class Gripper {
    public final List<String> grasped = new CopyOnWriteArrayList<>();

    @Action
    public void grasp(Symbol thing) {
        if (thing.getName().equals("glass")) {
            throw new IllegalStateException("too slippery");
        }
        grasped.add(thing.getName());
    }

    /** Blocks until interrupted (a cancel), at most a minute. */
    @Action
    public void hang() throws InterruptedException {
        Thread.sleep(60_000);
    }
}
