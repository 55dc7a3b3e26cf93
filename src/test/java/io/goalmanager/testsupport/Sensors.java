package io.goalmanager.testsupport;

import io.goalmanager.GoalManagerImpl;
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
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.Supplier;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * Observers and annotation variants: an observer binding free variables, observers of the wrong
 * shape or returning the wrong type, observable, inferable and side-effect annotations.
 */
public class Sensors {
    /** What registering a Sensors logs, because {@link #lookOdd} is not of the observer shape. */
    public static final String ODD_OBSERVER_WARNING = "WARN io.goalmanager.testsupport.Sensors.lookOdd has @Observes but "
            + "is not List<Map<Variable,Symbol>> lookOdd(Term): it is not used as an observer";

    /**
     * Starts a run that registers a Sensors: asserts the one warning that registration provokes, and
     * keeps it off the console.
     */
    public static ScriptRun start(Supplier<ScriptRun> start) {
        try (LogCapture log = LogCapture.of(GoalManagerImpl.class)) {
            ScriptRun run = start.get();
            try {
                assertThat(log.messages()).containsExactly(ODD_OBSERVER_WARNING);
            } catch (AssertionError e) {
                run.close();
                throw e;
            }
            return run;
        }
    }

    public final List<String> calls = new CopyOnWriteArrayList<>();
    public final AtomicInteger colorLooks = new AtomicInteger();
    public final AtomicInteger weirdLooks = new AtomicInteger();
    /** Colours the camera sees: object to colour. */
    public final Map<String, String> colors = new java.util.concurrent.ConcurrentHashMap<>();

    /** Observes {@code color(OBJ, ?c)}: binds the colour (or checks a given one). */
    @Action
    @Observes({"color(?obj,?c)"})
    public List<Map<Variable, Symbol>> lookAtColor(Term query) {
        colorLooks.incrementAndGet();
        List<Map<Variable, Symbol>> out = new ArrayList<>();
        Symbol obj = query.getArgs().get(0);
        Symbol c = query.getArgs().get(1);
        String seen = colors.get(obj.getName());
        if (seen == null) {
            return out;
        }
        if (c instanceof Variable) {
            Map<Variable, Symbol> b = new HashMap<>();
            b.put((Variable) c, new Symbol(seen));
            out.add(b);
        } else if (c.getName().equals(seen)) {
            out.add(new HashMap<>());
        }
        return out;
    }

    /** Declared as an observer, but returns strings instead of bindings. */
    @Action
    @Observes({"weird(?x)"})
    @SuppressWarnings({"rawtypes", "unchecked"})
    public List lookWeird(Term query) {
        weirdLooks.incrementAndGet();
        List l = new ArrayList();
        l.add("yes it is weird");
        return l;
    }

    /** Not of the observer shape (returns a String): used as a plain action, never as an observer. */
    @Action
    @Observes({"odd(?x)"})
    public String lookOdd(Term query) {
        calls.add("lookOdd");
        return "odd";
    }

    @Action
    @Effect(effects = {"lit(lamp)"}, type = EffectType.SUCCESS, observable = {"lit(lamp)"})
    public void switchOn() {
        calls.add("switchOn");
    }

    @Action
    @Condition(condition = {"color(?obj,red)"}, type = ConditionType.PRE, inferable = {"color(?obj,red)"})
    public void paintOver(Symbol obj) {
        calls.add("paintOver(" + obj + ")");
    }

    @Action
    @Condition(condition = {"color(?obj,red)"}, type = ConditionType.PRE)
    public void admire(Symbol obj) {
        calls.add("admire(" + obj + ")");
    }

    @Action
    @Condition(condition = {"weird(?obj)"}, type = ConditionType.PRE)
    public void handleWeird(Symbol obj) {
        calls.add("handleWeird(" + obj + ")");
    }

    @Action
    @Condition(condition = {"odd(?obj)"}, type = ConditionType.PRE)
    public void handleOdd(Symbol obj) {
        calls.add("handleOdd(" + obj + ")");
    }

    @Action
    @Effect(effects = {"cleaned(?thing)"}, type = EffectType.SUCCESS, sideEffect = {"wet(?thing)"})
    public void mop(Symbol thing) {
        calls.add("mop(" + thing + ")");
    }
}
