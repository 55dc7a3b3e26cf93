package io.goalmanager.testsupport;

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
import java.util.TreeSet;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;

/**
 * A test component: a table with things on it that an arm picks up and eyes observe, a few
 * primitives that throw, sleep or ignore interrupts, and a record of every call made.
 * One instance per test (no static state).
 */
public class TestRobot {
    /** Every primitive call, as {@code name(args)}, in call order. */
    public final List<String> calls = new CopyOnWriteArrayList<>();
    public final AtomicInteger observations = new AtomicInteger();
    /** Things on the table (observed by {@link #lookAtTable}). */
    public final Set<String> onTable = ConcurrentHashMap.newKeySet();
    /** Counted down whenever {@link #work} or {@link #stubbornWork} starts. */
    public final CountDownLatch workStarted = new CountDownLatch(1);
    /** Set when {@link #work} or {@link #stubbornWork} saw an interrupt. */
    public volatile boolean workInterrupted;
    public volatile boolean workFinished;

    public TestRobot(String... onTable) {
        this.onTable.addAll(List.of(onTable));
    }

    /** Calls of the primitive {@code name} so far. */
    public int count(String name) {
        return (int) calls.stream().filter(c -> c.startsWith(name + "(")).count();
    }

    public boolean awaitWorkStarted(long millis) {
        try {
            return workStarted.await(millis, TimeUnit.MILLISECONDS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return false;
        }
    }

    @Action
    @Condition(condition = {"on(table,?object)"}, type = ConditionType.PRE, observable = {"on(table,?object)"})
    @Effect(effects = {"holding(?actor,?object)"}, type = EffectType.SUCCESS)
    @Effect(effects = {"touched(?object)"}, type = EffectType.ALWAYS)
    public void pickUp(Symbol object) {
        calls.add("pickUp(" + object + ")");
        onTable.remove(object.getName());
    }

    @Action
    @Observes({"on(table,?object)"})
    public List<Map<Variable, Symbol>> lookAtTable(Term query) {
        observations.incrementAndGet();
        List<Map<Variable, Symbol>> result = new ArrayList<>();
        Symbol what = query.getArgs().get(1);
        if (what instanceof Variable) {
            for (String name : new TreeSet<>(onTable)) {
                Map<Variable, Symbol> binding = new HashMap<>();
                binding.put((Variable) what, new Symbol(name));
                result.add(binding);
            }
        } else if (onTable.contains(what.getName())) {
            result.add(new HashMap<>());
        }
        return result;
    }

    /** Receives the actor: its first parameter is named {@code actor}. */
    @Action
    public String greet(String actor, String name) {
        calls.add("greet(" + actor + "," + name + ")");
        return actor + " greets " + name;
    }

    /** Does not receive the actor. */
    @Action
    public int twice(int n) {
        calls.add("twice(" + n + ")");
        return 2 * n;
    }

    @Action
    @Effect(effects = {"exploded(?actor)"}, type = EffectType.FAILURE)
    public void explode(String message) {
        calls.add("explode(" + message + ")");
        throw new IllegalStateException(message);
    }

    /** Sleeps, stopping early when interrupted. */
    @Action
    public void work(long millis) {
        calls.add("work(" + millis + ")");
        workStarted.countDown();
        try {
            Thread.sleep(millis);
            workFinished = true;
        } catch (InterruptedException e) {
            workInterrupted = true;
            Thread.currentThread().interrupt();
        }
    }

    /** Like {@link #work}, but only while the actor is powered (an overall condition). */
    @Action
    @Condition(condition = {"powered(?actor)"}, type = ConditionType.OVERALL)
    public void drill(long millis) {
        work(millis);
    }

    /** Puts a thing on the table (no declared effects: the eyes see it). */
    @Action
    public void place(Symbol object) {
        calls.add("place(" + object + ")");
        onTable.add(object.getName());
    }

    /** Runs for {@code millis} whatever happens: interrupts are ignored. */
    @Action
    public void stubbornWork(long millis) {
        calls.add("stubbornWork(" + millis + ")");
        workStarted.countDown();
        long deadline = System.nanoTime() + TimeUnit.MILLISECONDS.toNanos(millis);
        long left;
        while ((left = deadline - System.nanoTime()) > 0) {
            try {
                TimeUnit.NANOSECONDS.sleep(left);
            } catch (InterruptedException e) {
                workInterrupted = true;
            }
        }
        workFinished = true;
    }
}
