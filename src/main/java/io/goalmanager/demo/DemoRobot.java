package io.goalmanager.demo;

import io.goalmanager.annotations.Action;
import io.goalmanager.annotations.Condition;
import io.goalmanager.annotations.ConditionType;
import io.goalmanager.annotations.Effect;
import io.goalmanager.annotations.EffectType;
import io.goalmanager.annotations.Observes;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.concurrent.ConcurrentHashMap;

/**
 * The robot of the bundled demo ({@code scripts/demo/}): a small simulated house (hallway,
 * kitchen, living room, bedroom) with things lying around. The robot drives between adjacent
 * rooms, looks around the room it is in (an observer: it only sees what is there), and picks up
 * and puts down things. Its primitives print what the robot does, so a run reads like a story.
 */
public class DemoRobot {
    private static final Map<String, Set<String>> DOORS = Map.of(
            "hallway", Set.of("kitchen", "livingroom", "bedroom"),
            "kitchen", Set.of("hallway"),
            "livingroom", Set.of("hallway"),
            "bedroom", Set.of("hallway"));

    private final Map<String, String> where = new ConcurrentHashMap<>();
    private volatile String room = "hallway";
    private volatile String holding;
    private final long stepMillis;

    /** The demo house: a mug in the living room, a book in the kitchen, socks in the hallway. */
    public DemoRobot() {
        this(150);
    }

    /** @param stepMillis how long each movement takes (0 in tests) */
    public DemoRobot(long stepMillis) {
        this.stepMillis = stepMillis;
        where.put("mug", "livingroom");
        where.put("book", "kitchen");
        where.put("socks", "hallway");
    }

    /** Drives through a door into an adjacent room. */
    @Action
    @Condition(condition = {"at(?actor,?from)"}, type = ConditionType.PRE)
    @Condition(condition = {"door(?from,?to)"}, type = ConditionType.PRE, inferable = {"door(?from,?to)"})
    @Effect(effects = {"at(?actor,?to)", "not(at(?actor,?from))"}, type = EffectType.SUCCESS)
    public void drive(Symbol actor, Symbol from, Symbol to) throws InterruptedException {
        if (!room.equals(from.getName()) || !DOORS.getOrDefault(from.getName(), Set.of()).contains(to.getName())) {
            throw new IllegalStateException("cannot drive from " + from.getName() + " to " + to.getName()
                    + " (the robot is in the " + room + ")");
        }
        Thread.sleep(stepMillis);
        room = to.getName();
        System.out.println("INFO  " + actor.getName() + " drives from the " + from.getName() + " into the " + to.getName());
    }

    /** Looks around the current room: it sees only what lies there. */
    @Action
    @Observes({"in(?object,?room)"})
    public List<Map<Variable, Symbol>> lookAround(Term query) {
        List<Map<Variable, Symbol>> seen = new ArrayList<>();
        Symbol what = query.getArgs().get(0);
        Symbol place = query.getArgs().get(1);
        if (!place.isVariable() && !place.getName().equals(room)) {
            return seen; // another room: the camera cannot tell
        }
        for (Map.Entry<String, String> e : new TreeMap<>(where).entrySet()) {
            if (!e.getValue().equals(room) || (!what.isVariable() && !what.getName().equals(e.getKey()))) {
                continue;
            }
            Map<Variable, Symbol> b = new HashMap<>();
            if (what.isVariable()) {
                b.put((Variable) what, new Symbol(e.getKey()));
            }
            if (place.isVariable()) {
                b.put((Variable) place, new Symbol(room));
            }
            seen.add(b);
        }
        return seen;
    }

    /** Picks up a thing lying in the current room (the camera must see it). */
    @Action
    @Condition(condition = {"handsFree(?actor)"}, type = ConditionType.PRE)
    @Condition(condition = {"in(?object,?room)"}, type = ConditionType.PRE, observable = {"in(?object,?room)"})
    @Effect(effects = {"holding(?actor,?object)", "not(handsFree(?actor))"}, type = EffectType.SUCCESS)
    public void pickUp(Symbol actor, Symbol object, Symbol room) throws InterruptedException {
        if (!room.getName().equals(this.room) || !this.room.equals(where.get(object.getName()))) {
            throw new IllegalStateException(object.getName() + " is not here");
        }
        Thread.sleep(stepMillis / 2);
        where.remove(object.getName());
        holding = object.getName();
        System.out.println("INFO  " + actor.getName() + " picks up the " + object.getName() + " in the " + room.getName());
    }

    /** Puts the thing it holds down in the current room. */
    @Action
    @Condition(condition = {"holding(?actor,?object)"}, type = ConditionType.PRE)
    @Effect(effects = {"handsFree(?actor)", "not(holding(?actor,?object))", "in(?object,?room)"},
            type = EffectType.SUCCESS, observable = {"in(?object,?room)"})
    public void putDown(Symbol actor, Symbol object, Symbol room) throws InterruptedException {
        if (!object.getName().equals(holding) || !room.getName().equals(this.room)) {
            throw new IllegalStateException("cannot put down " + object.getName() + " in the " + room.getName());
        }
        Thread.sleep(stepMillis / 2);
        holding = null;
        where.put(object.getName(), this.room);
        System.out.println("INFO  " + actor.getName() + " puts the " + object.getName() + " down in the " + room.getName());
    }

    /** Where the simulated robot is (for tests). */
    public String getRoom() {
        return room;
    }

    /** Where a thing lies, null while held (for tests). */
    public String whereIs(String thing) {
        return where.get(thing);
    }
}
