// Picking things up and putting them down with the arm.
import io.goalmanager.fol.Symbol;

() = fetch["bring an object from a room"](Symbol ?object, Symbol ?room) {
    conditions : {
        pre : located(?object, ?room);
    }
    effects : {
        success : holding(?actor, ?object);
        success : ~located(?object, ?room);
    }
    goal:at(?actor, ?room);
    act:grasp(?object);
    op:log("info", "got the ?object from the ?room");
}

() = putAway(Symbol ?object, Symbol ?place = shelf) {
    conditions : {
        pre : holding(?actor, ?object);
    }
    effects : {
        success : located(?object, ?place);
        success : ~holding(?actor, ?object);
    }
    act:release(?object);
    op:log("info", "put the ?object on the ?place");
}
