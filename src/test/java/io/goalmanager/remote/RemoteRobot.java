package io.goalmanager.remote;

import io.goalmanager.action.ActionStatus;
import io.goalmanager.annotations.Action;
import io.goalmanager.annotations.Condition;
import io.goalmanager.annotations.ConditionType;
import io.goalmanager.annotations.Effect;
import io.goalmanager.annotations.EffectType;
import io.goalmanager.annotations.Observes;
import io.goalmanager.execution.ActionFailure;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;

import java.io.PrintStream;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import java.util.concurrent.ConcurrentHashMap;

/**
 * The test component run remotely (in a child JVM, through {@link RemoteComponent#main}) and, for
 * comparison, in the Goal Manager's own process: an arm, eyes on a table, primitives that fail,
 * return values, sleep or pause. It says what happens to it on stdout ({@code EVENT ...} lines),
 * which the tests read from the child's output file.
 */
public class RemoteRobot {
    private final Set<String> onTable = ConcurrentHashMap.newKeySet();
    private final PrintStream events;

    /** Events on stdout (the remote copy). */
    public RemoteRobot() {
        this(System.out);
    }

    /** @param events where the events go (the copy in the test's own process) */
    public RemoteRobot(PrintStream events) {
        this.events = events;
        onTable.add("mug");
        onTable.add("plate");
    }

    private void event(String text) {
        events.println("EVENT " + text);
        events.flush();
    }

    @Action
    @Condition(condition = {"on(table,?object)"}, type = ConditionType.PRE, observable = {"on(table,?object)"})
    @Effect(effects = {"holding(?actor,?object)"}, type = EffectType.SUCCESS)
    @Effect(effects = {"touched(?object)"}, type = EffectType.ALWAYS)
    public void pickUp(Symbol object) {
        onTable.remove(object.getName());
        event("pickUp " + object);
    }

    @Action
    @Observes({"on(table,?object)"})
    public List<Map<Variable, Symbol>> lookAtTable(Term query) {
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
        return actor + " greets " + name;
    }

    @Action
    public int twice(int n) {
        return 2 * n;
    }

    @Action
    public Symbol where(Symbol object) {
        return new Predicate("on", new Symbol("table"), object);
    }

    @Action
    @Effect(effects = {"exploded(?actor)"}, type = EffectType.FAILURE)
    public void explode(String message) {
        throw new IllegalStateException(message);
    }

    /** Fails with the status named, as a Java primitive may by throwing an ActionFailure. */
    @Action
    public void refuse(String status) {
        throw new ActionFailure(ActionStatus.valueOf(status), new Predicate("not", new Predicate("allowed", new Symbol("here"))));
    }

    /** Sleeps, stopping early when interrupted (a cancel). */
    @Action
    @Effect(effects = {"interrupted(work)"}, type = EffectType.NONPERF)
    public void work(long millis) {
        event("work started " + CallControl.goalId());
        try {
            Thread.sleep(millis);
            event("work finished " + CallControl.goalId());
        } catch (InterruptedException e) {
            event("work interrupted " + CallControl.goalId());
            Thread.currentThread().interrupt();
        }
    }

    /** Like {@link #work}, but only while the actor is powered (an overall condition). */
    @Action
    @Condition(condition = {"powered(?actor)"}, type = ConditionType.OVERALL)
    public void drill(long millis) {
        work(millis);
    }

    /** Counts {@code steps} steps of 20 ms, pausing while its goal is suspended (a suspendable action). */
    @Action
    public int steps(int steps) throws InterruptedException {
        int done = 0;
        for (int i = 0; i < steps; i++) {
            CallControl.pausePoint();
            Thread.sleep(20);
            done++;
            event("step " + done);
        }
        return done;
    }

    /** Quick: for many calls in parallel. */
    @Action
    @Effect(effects = {"echoed(?n)"}, type = EffectType.SUCCESS)
    public int echo(int n) {
        return n;
    }
}
