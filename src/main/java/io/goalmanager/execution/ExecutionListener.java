package io.goalmanager.execution;

/** Told when actions start and end in any goal (the trace, the service's event stream). Must be quick. */
public interface ExecutionListener {
    void actionStarted(ActionInterpreter interpreter, ContextRecord action);

    void actionEnded(ActionInterpreter interpreter, ContextRecord action);
}
