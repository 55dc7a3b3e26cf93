// The demo robot's action library: going from room to room, finding things and tidying up.
//
//   bin/goal-manager -once -dbfile scripts/demo/robot.asl -beliefinit scripts/demo/house.pl \
//       -component io.goalmanager.demo.DemoRobot -goal 'tidyUp(self)'
//
// The primitives (drive, lookAround, pickUp, putDown) come from io.goalmanager.demo.DemoRobot;
// the house (doors, where the robot starts, where things belong) from house.pl.

() = adjacent["true when a door joins the two rooms"](Symbol ?a, Symbol ?b) {
  conditions : {
    pre infer : door(?a, ?b);
  }
}

() = goTo["go to a room, through the hallway when there is no door between"](Symbol ?room) {
  Symbol !here;
  benefit = 2.0;
  cost = 1.0;
  conditions : {
    pre : at(?actor, !here);
  }
  effects : {
    success : at(?actor, ?room);
  }
  if (op:==(!here, ?room)) {
    return;
  }
  if (~act:adjacent(!here, ?room)) {
    act:drive(!here, hallway);
    !here = hallway;
  }
  act:drive(!here, ?room);
}

(Symbol ?room) = find["look for a thing: here first, then room by room until the camera sees it"](Symbol ?thing) {
  Symbol !here;
  java.util.List !rooms;
  conditions : {
    pre : at(?actor, !here);
  }
  if (obs:in(?thing, !here)) {
    op:log("info", "?actor sees the ?thing right here in the !here");
    ?room = !here;
    return;
  }
  !rooms = op:newArrayList("io.goalmanager.fol.Symbol");
  op:add(!rooms, hallway);
  op:add(!rooms, kitchen);
  op:add(!rooms, livingroom);
  op:add(!rooms, bedroom);
  foreach (!r : !rooms) {
    goal:at(?actor, !r);
    if (obs:in(?thing, !r)) {
      op:log("info", "?actor sees the ?thing in the !r");
      ?room = !r;
      return;
    }
  }
  exit(FAIL, not(found(?thing)));
}

() = bring["bring a thing to the room where it belongs"](Symbol ?thing) {
  Symbol !from;
  Symbol !to;
  benefit = 3.0;
  cost = 1.0;
  conditions : {
    pre infer : belongs(?thing, !to);
  }
  effects : {
    success : in(?thing, !to);
  }
  !from = act:find(?thing);
  if (op:==(!from, !to)) {
    op:log("info", "the ?thing is already in the !to");
    return;
  }
  act:pickUp(?thing, !from);
  goal:at(?actor, !to);
  act:putDown(?thing, !to);
  op:log("info", "?actor put the ?thing back in the !to");
}

() = tidyUp["put everything back where it belongs"]() {
  try {
    goal:in(mug, kitchen);
    goal:in(book, livingroom);
    goal:in(socks, bedroom);
  } catch (!why) {
    op:log("warn", "could not tidy up: !why");
    exit(FAIL, !why);
  } finally {
    goal:at(?actor, hallway);
  }
  op:log("info", "the house is tidy and ?actor is back in the hallway");
}
