package io.goalmanager.db;

import io.goalmanager.asl.ast.ActionDefinition;

/** An action written in ASL. */
public final class ScriptEntry extends ActionEntry {
    private final ActionDefinition definition;

    public ScriptEntry(ActionDefinition d, String source) {
        super(d.name(), d.description(), d.inputs(), d.returns(), d.conditions(), d.effects(),
                d.benefitOrDefault(), d.costOrDefault(), d.minUrgency() == null ? 0.0 : d.minUrgency(),
                d.maxUrgency() == null ? 1.0 : d.maxUrgency(), d.timeoutOrDefault(), d.locks(), d.observes(),
                d.hooks(), source, null);
        this.definition = d;
    }

    /** The definition as loaded (body included). */
    public ActionDefinition getDefinition() {
        return definition;
    }

    @Override
    public boolean isPrimitive() {
        return false;
    }
}
