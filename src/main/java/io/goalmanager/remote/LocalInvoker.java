package io.goalmanager.remote;

import io.goalmanager.db.PrimitiveEntry;
import io.goalmanager.execution.ActionFailure;
import io.goalmanager.execution.Values;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.goal.ActionStatus;
import io.goalmanager.remote.proto.CallResult;
import io.goalmanager.remote.proto.Invoke;
import io.goalmanager.remote.proto.Value;

import java.lang.reflect.InvocationTargetException;
import java.lang.reflect.Method;
import java.util.List;

/**
 * The component's side of a call: decodes the arguments, invokes the annotated method and
 * encodes its outcome, with the conversions and failures of a call in the Goal Manager's own
 * process.
 */
final class LocalInvoker {
    private final Object component;
    /** The announced actions, by their index in the Hello. */
    private final List<PrimitiveEntry> actions;

    LocalInvoker(Object component, List<PrimitiveEntry> actions) {
        this.component = component;
        this.actions = actions;
    }

    /** Calls the method as the Goal Manager would in its own process: the same conversions, the same failures. */
    CallResult invoke(RunningCall c, Invoke inv) {
        long id = inv.getCall();
        if (inv.getAction() >= actions.size()) {
            return CallOutcomes.failure(id, ActionStatus.FAIL_NOTFOUND, new Predicate("not", new Predicate("found",
                    new Symbol(inv.getName()))));
        }
        PrimitiveEntry e = actions.get(inv.getAction());
        Method m = e.getMethod();
        Class<?>[] types = m.getParameterTypes();
        Object[] javaArgs = new Object[types.length];
        int k = 0;
        try {
            if (e.passesActor()) {
                javaArgs[k] = Values.convert(WireValues.decode(inv.getActor()), types[k]);
                k++;
            }
            for (Value v : inv.getArgsList()) {
                if (k >= types.length) {
                    break;
                }
                javaArgs[k] = Values.convert(WireValues.decode(v), types[k]);
                k++;
            }
        } catch (ClassCastException | IllegalArgumentException x) {
            return CallOutcomes.failure(id, ActionStatus.FAIL, new Predicate("badArgument", new Symbol(e.getName()),
                    new Symbol(String.valueOf(x.getMessage()))));
        }
        if (k < types.length) {
            return CallOutcomes.failure(id, ActionStatus.FAIL_NOTFOUND, new Predicate("missingArgument",
                    new Symbol(e.getName())));
        }
        Object value;
        try {
            value = m.invoke(component, javaArgs);
        } catch (InvocationTargetException x) {
            Throwable cause = x.getCause();
            if (c.isCancelled()) {
                return CallOutcomes.canceled(id);
            }
            if (cause instanceof ActionFailure) {
                ActionFailure f = (ActionFailure) cause;
                return CallOutcomes.failure(id, f.getStatus(), f.getCondition());
            }
            return CallOutcomes.failure(id, ActionStatus.FAIL, CallOutcomes.exception(cause));
        } catch (IllegalAccessException x) {
            return CallOutcomes.failure(id, ActionStatus.FAIL, CallOutcomes.exception(x));
        }
        if (c.isCancelled()) {
            return CallOutcomes.canceled(id);
        }
        try {
            if (e.isObserver()) {
                return value instanceof List ? CallOutcomes.solutions(id, (List<?>) value)
                        : CallOutcomes.failure(id, ActionStatus.FAIL_RETURNVALUE, null);
            }
            return CallOutcomes.success(id, value);
        } catch (IllegalArgumentException x) {
            return CallOutcomes.failure(id, ActionStatus.FAIL_RETURNVALUE, new Predicate("badValue",
                    new Symbol(e.getName()), new Symbol(x.getMessage())));
        }
    }
}
