// tsc: passes exactly the arguments written; the actor prefix only chooses whose primitives.
() = passesWhatIsWritten() {
    Symbol !arg = op:createSymbol("one");
    tsc:tsc3(?actor, !arg);
    ?actor.tsc:tsc3(?actor, !arg);
    tsc:tsc3(two, !arg);
    tsc:tsc2(!arg);
}

() = theActorIsNotAddedForYou() {
    Symbol !arg = op:createSymbol("one");
    tsc:tsc3(!arg);
}

() = ownPrimitive() {
    ?actor.tsc:tsc1();
}

() = hugosPrimitive() {
    hugo.tsc:tsc1();
}
