// The kit tests' script: fetching things from the table with the Gripper component.

() = fetch["picks up a thing that lies on the table"](Symbol ?thing) {
    conditions : {
        pre : on(table, ?thing);
    }
    effects : {
        success : holding(?actor, ?thing);
        success : not(on(table, ?thing));
    }
    op:log("info", "reaching for ?thing");
    act:grasp(?thing);
    op:log("info", "got ?thing");
}

() = setTable["fetches the mug, the glass and the plate, in this order"]() {
    Symbol !next = mug;
    act:fetch(!next);
    !next = glass;
    act:fetch(!next);
    !next = plate;
    act:fetch(!next);
}

() = wait["blocks in the gripper until cancelled"]() {
    op:log("info", "waiting");
    act:hang();
}
