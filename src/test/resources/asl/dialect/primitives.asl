// tsc: calls with parenthesised targets, calls without parentheses, a goal held in a variable
() = toPose["goes to a stored pose"](edu.tufts.hrilab.fol.Symbol ?pose) {
    java.lang.Object !target;

    op:log(debug, "[toPose] ?pose");
    (!target) = tsc:poseFor(?pose);
    tsc:moveTo(!target);
}

() = bob["moves down and back up"](java.lang.Double ?dist) {
    java.lang.Double !back;
    (!back) = op:*(?dist, -1.0);
    tsc:moveZ(?dist);
    tsc:moveZ(!back);
}

() = reachState(edu.tufts.hrilab.fol.Symbol ?thing, edu.tufts.hrilab.fol.Symbol ?place) {
   edu.tufts.hrilab.fol.Predicate !state;

   (!state) =op:invokeStaticMethod("io.goalmanager.fol.Fol", "parsePredicate", "at(?thing,?place)");
   goal:!state;
}

() = countDown(){
  java.lang.Integer !left;

  (!left) = act:pendingCount();
  (!left) = op:-(!left,4);
  !left = act:pendingCountNow;
  !left = op:newObject(java.lang.Integer, 3);
  act:report(!left);
}

() = blocks(edu.tufts.hrilab.fol.Symbol ?block:physobj) {
    conditions : {
        pre : clear(?block);
        pre : handempty(?actor);
    }
    effects : {
        success : not(clear(?block));
        success : holding(?actor, ?block);
    }

    op: log ("info",">> picking ?block");
}
