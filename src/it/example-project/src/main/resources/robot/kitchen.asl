// Fetching things from the kitchen table.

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
}

() = tidyUp["fetches the mug, then the plate"]() {
    act:fetch(mug);
    act:fetch(plate);
}
