// Navigation of a mobile robot between the rooms of a flat.

// Drive along a known route: fast, but only from the hallway.
() = driveTo["drive to a room along a mapped route"](Symbol ?room) {
    benefit = 5.0;
    cost = 1.0;
    locks : base;
    conditions : {
        pre : at(?actor, hallway);
        overall : ~emergencyStop(?actor);
    }
    effects : {
        success : at(?actor, ?room);
        success : ~at(?actor, hallway);
    }
    op:log("info", "driving from the hallway to ?room");
    op:sleep(150);
}

// Explore towards a room: slow, works from anywhere.
() = exploreTo["find the way to a room without a map"](Symbol ?room) {
    benefit = 5.0;
    cost = 4.0;
    locks : base;
    effects : {
        success : at(?actor, ?room);
    }
    op:log("info", "exploring my way to ?room");
    op:sleep(250);
}

() = returnToDock() {
    effects : {
        success : docked(?actor);
    }
    goal:at(?actor, hallway);
    op:log("info", "docking");
    op:sleep(100);
}
