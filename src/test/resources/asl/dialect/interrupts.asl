// onInterrupt hooks in the forms DIARC scripts use
() = guide["?actor leads ?visitor to ?room"](edu.tufts.hrilab.fol.Symbol ?room, edu.tufts.hrilab.fol.Symbol ?visitor = "current") {
    onInterrupt :{
        cancel: tsc:hideBanner();
        suspend: tsc:hideBanner();
        resume: tsc:showBanner("Please follow me to ?room, ?visitor.");
    }
    java.lang.Float !wait;
    edu.tufts.hrilab.fol.Symbol !unknown = unknown;
    java.lang.Boolean !banner = false;
    edu.tufts.hrilab.fol.Predicate !ackForm = "ack(X)";

    (!wait) = act:getWaitTime();
    act:showBanner("Please follow me to ?room, ?visitor.");
    act:goTo(?room, !banner);
}

() = patrol() {
    onInterrupt : {
        suspend : ?actor.act:stopMoving();
        resume : reset;
    }
    while (true) {
        act:nextWaypoint();
    }
}

() = watch() {
    onInterrupt : {
      cancel : goal:idle(?actor);
    }
    op:sleep(100);
}
