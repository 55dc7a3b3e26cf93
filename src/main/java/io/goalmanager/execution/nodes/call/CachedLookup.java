package io.goalmanager.execution.nodes.call;

import io.goalmanager.db.ActionEntry;
import io.goalmanager.fol.Symbol;

/**
 * A call site's last lookup, in one object so that async blocks running the same node never
 * see one lookup's entry with another's actor.
 */
final class CachedLookup {
    final long version;
    final Symbol actor;
    final int arity;
    final ActionEntry entry;

    CachedLookup(long version, Symbol actor, int arity, ActionEntry entry) {
        this.version = version;
        this.actor = actor;
        this.arity = arity;
        this.entry = entry;
    }

    /** True when this lookup was made for this database version, actor and number of arguments. */
    boolean holdsFor(long version, Symbol actor, int arity) {
        return this.version == version && this.arity == arity && actor.equals(this.actor);
    }
}
