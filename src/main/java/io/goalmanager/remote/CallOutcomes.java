package io.goalmanager.remote;

import io.goalmanager.action.ActionStatus;
import io.goalmanager.action.Values;
import io.goalmanager.execution.ActionFailure;
import io.goalmanager.fol.Fol;
import io.goalmanager.fol.FolParseException;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;
import io.goalmanager.remote.proto.CallResult;
import io.goalmanager.remote.proto.CallStatus;
import io.goalmanager.remote.proto.Solution;
import io.goalmanager.remote.proto.Value;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/** How a call ended, on the wire ({@code CallResult}) and as the interpreter sees it. */
final class CallOutcomes {
    private CallOutcomes() {
    }

    // ------------------------------------------------------------------ component side

    static CallResult success(long call, Object value) {
        return CallResult.newBuilder().setCall(call).setStatus(CallStatus.STATUS_SUCCESS)
                .setValue(WireValues.encode(value)).build();
    }

    /** An observer's solutions. */
    static CallResult solutions(long call, List<?> solutions) {
        CallResult.Builder b = CallResult.newBuilder().setCall(call).setStatus(CallStatus.STATUS_SUCCESS);
        for (Object s : solutions) {
            if (!(s instanceof Map)) {
                return failure(call, ActionStatus.FAIL_RETURNVALUE, new Predicate("notBindings",
                        new Symbol(s == null ? "null" : s.getClass().getName())));
            }
            Solution.Builder sb = Solution.newBuilder();
            for (Map.Entry<?, ?> e : ((Map<?, ?>) s).entrySet()) {
                if (e.getKey() instanceof Variable && e.getValue() != null) {
                    sb.putBindings(((Variable) e.getKey()).getName(), WireValues.encode(Values.toSymbol(e.getValue())));
                }
            }
            b.addSolutions(sb);
        }
        return b.build();
    }

    static CallResult failure(long call, ActionStatus status, Term condition) {
        return CallResult.newBuilder().setCall(call).setStatus(status(status))
                .setFailCondition(condition == null ? "" : condition.toString()).build();
    }

    static CallResult canceled(long call) {
        return CallResult.newBuilder().setCall(call).setStatus(CallStatus.STATUS_CANCEL).build();
    }

    /** The fail condition of a Java exception, as for a primitive in the Goal Manager's process. */
    static Term exception(Throwable t) {
        return new Predicate("exception", new Symbol(t.getClass().getName()),
                new Symbol(t.getMessage() == null ? "" : t.getMessage()));
    }

    private static CallStatus status(ActionStatus s) {
        switch (s) {
            case SUCCESS:
                return CallStatus.STATUS_SUCCESS;
            case FAIL_FORBIDDEN:
                return CallStatus.STATUS_FAIL_FORBIDDEN;
            case FAIL_PRECONDITIONS:
                return CallStatus.STATUS_FAIL_PRECONDITIONS;
            case FAIL_OVERALLCONDITIONS:
                return CallStatus.STATUS_FAIL_OVERALLCONDITIONS;
            case FAIL_POSTCONDITIONS:
                return CallStatus.STATUS_FAIL_POSTCONDITIONS;
            case FAIL_OBLIGATIONS:
                return CallStatus.STATUS_FAIL_OBLIGATIONS;
            case FAIL_NOTFOUND:
                return CallStatus.STATUS_FAIL_NOTFOUND;
            case FAIL_RETURNVALUE:
                return CallStatus.STATUS_FAIL_RETURNVALUE;
            case CANCEL:
                return CallStatus.STATUS_CANCEL;
            default:
                return CallStatus.STATUS_FAIL; // FAIL and the statuses a primitive cannot end with
        }
    }

    // ------------------------------------------------------------------ Goal Manager side

    /**
     * The return value of a finished call (an observer's: its solutions as bindings).
     *
     * @throws ActionFailure when it failed
     */
    static Object value(CallResult r, boolean observer, String action) {
        ActionStatus s = status(r.getStatus());
        if (s != ActionStatus.SUCCESS) {
            Term condition = condition(r.getFailCondition());
            if (s == ActionStatus.CANCEL) {
                // the component stopped on its own (nobody asked it to): the action failed
                throw new ActionFailure(ActionStatus.FAIL, condition != null ? condition
                        : new Predicate("canceled", new Symbol(action)));
            }
            throw new ActionFailure(s, condition);
        }
        try {
            if (observer) {
                List<Map<Variable, Symbol>> out = new ArrayList<>(r.getSolutionsCount());
                for (Solution sol : r.getSolutionsList()) {
                    Map<Variable, Symbol> b = new HashMap<>();
                    for (Map.Entry<String, Value> e : sol.getBindingsMap().entrySet()) {
                        b.put(new Variable(e.getKey()), Values.toSymbol(WireValues.decode(e.getValue())));
                    }
                    out.add(b);
                }
                return out;
            }
            return WireValues.decode(r.getValue());
        } catch (IllegalArgumentException e) {
            throw new ActionFailure(ActionStatus.FAIL_RETURNVALUE, new Predicate("badValue", new Symbol(action),
                    new Symbol(e.getMessage())));
        }
    }

    private static ActionStatus status(CallStatus s) {
        switch (s) {
            case STATUS_SUCCESS:
                return ActionStatus.SUCCESS;
            case STATUS_FAIL_FORBIDDEN:
                return ActionStatus.FAIL_FORBIDDEN;
            case STATUS_FAIL_PRECONDITIONS:
                return ActionStatus.FAIL_PRECONDITIONS;
            case STATUS_FAIL_OVERALLCONDITIONS:
                return ActionStatus.FAIL_OVERALLCONDITIONS;
            case STATUS_FAIL_POSTCONDITIONS:
                return ActionStatus.FAIL_POSTCONDITIONS;
            case STATUS_FAIL_OBLIGATIONS:
                return ActionStatus.FAIL_OBLIGATIONS;
            case STATUS_FAIL_NOTFOUND:
                return ActionStatus.FAIL_NOTFOUND;
            case STATUS_FAIL_RETURNVALUE:
                return ActionStatus.FAIL_RETURNVALUE;
            case STATUS_CANCEL:
                return ActionStatus.CANCEL;
            default:
                return ActionStatus.FAIL; // STATUS_FAIL, and statuses of a newer contract
        }
    }

    /** A fail condition's text as a term; text that does not parse is kept as a quoted constant. */
    private static Term condition(String text) {
        if (text.isEmpty()) {
            return null;
        }
        try {
            Symbol s = Fol.parse(text);
            return s instanceof Term ? (Term) s : new Predicate(s.getName());
        } catch (FolParseException e) {
            return new Predicate("failed", new Symbol(text));
        }
    }
}
