// A robot in a small flat: rooms joined by doors that may be closed, things to carry.
// connects(DOOR, FROM, TO) facts say which door joins which rooms (both ways).

() = openDoor(Symbol ?d) {
  Symbol !here;
  Symbol !there;
  conditions : {
    pre : at(?actor, !here);
    pre : connects(?d, !here, !there);
    pre : closed(?d);
  }
  effects : {
    success : open(?d);
    success : not(closed(?d));
  }
  op:log("info", "?actor opens ?d");
}

() = closeDoor(Symbol ?d) {
  Symbol !here;
  Symbol !there;
  conditions : {
    pre : at(?actor, !here);
    pre : connects(?d, !here, !there);
    pre : open(?d);
  }
  effects : {
    success : closed(?d);
    success : not(open(?d));
  }
  op:log("info", "?actor closes ?d");
}

() = walk(Symbol ?to) {
  Symbol !from;
  Symbol !d;
  conditions : {
    pre : at(?actor, !from);
    pre : connects(!d, !from, ?to);
    pre : open(!d);
  }
  effects : {
    success : at(?actor, ?to);
    success : not(at(?actor, !from));
  }
  op:log("info", "?actor walks from !from to ?to");
}

() = pickUp(Symbol ?thing) {
  Symbol !room;
  conditions : {
    pre : at(?actor, !room);
    pre : in(?thing, !room);
    pre : handsFree(?actor);
  }
  effects : {
    success : holding(?actor, ?thing);
    success : not(in(?thing, !room));
    success : not(handsFree(?actor));
  }
  op:log("info", "?actor picks up ?thing");
}

() = putDown(Symbol ?thing) {
  Symbol !room;
  conditions : {
    pre : at(?actor, !room);
    pre : holding(?actor, ?thing);
  }
  effects : {
    success : in(?thing, !room);
    success : handsFree(?actor);
    success : not(holding(?actor, ?thing));
  }
  op:log("info", "?actor puts down ?thing");
}

// A script that needs a plan inside it: goal: steps plan too.
() = fetchMug() {
  goal:holding(?actor, mug);
  op:log("info", "?actor has the mug");
}
