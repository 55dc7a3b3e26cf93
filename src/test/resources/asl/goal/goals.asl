// Goals: action signatures, state goals, selection, the goal layer inside scripts.

() = walkForward() {
  op:log("info", "?actor walks forward");
}

() = say(java.lang.String ?text) {
  op:log("info", "?actor says ?text");
}

() = walk(Symbol ?to) {
  benefit = 5.0;
  cost = 1.0;
  conditions : {
    pre : at(?actor, hallway);
  }
  effects : {
    success : at(?actor, ?to);
    success : not(at(?actor, hallway));
  }
  op:log("info", "walk ?actor to ?to");
}

() = crawl(Symbol ?to) {
  benefit = 5.0;
  cost = 3.0;
  effects : {
    success : at(?actor, ?to);
  }
  op:log("info", "crawl ?actor to ?to");
}

() = tour() {
  goal:at(?actor, kitchen);
  goal:at(?actor, garden);
}

// ties: same utility, the first loaded wins
() = paintBlue(Symbol ?thing) {
  benefit = 2.0;
  cost = 1.0;
  effects : {
    success : painted(?thing);
  }
  op:log("info", "blue ?thing");
}

() = paintGreen(Symbol ?thing) {
  benefit = 3.0;
  cost = 2.0;
  effects : {
    success : painted(?thing);
  }
  op:log("info", "green ?thing");
}

// a candidate through an always effect
() = ring() {
  effects : {
    always : rang(bell);
  }
  op:log("info", "ringing");
}

// runs, but the goal does not hold afterwards
() = fakeOpen(Symbol ?what) {
  effects : {
    success : open(?what);
    success : not(open(?what));
  }
  op:log("info", "pretending to open ?what");
}

// only candidate for locked goals, never permissible
() = unlock(Symbol ?what) {
  conditions : {
    pre : key(?what);
  }
  effects : {
    success : unlocked(?what);
  }
}

() = force(Symbol ?what) {
  effects : {
    success : unlocked(?what);
  }
}

() = goalInside() {
  try {
    goal:flying(?actor);
  } catch(FAIL_NOTFOUND, !e) {
    op:log("info", "no way to fly: !e");
  }
  goal:painted(wall);
  op:log("info", "wall painted");
}

// multi-agent
() = standUp() {
  effects : {
    success : standing(?actor);
  }
  op:log("info", "?actor stands up");
}

() = allStanding() {
  conditions : {
    pre : standing(robot1);
    pre : standing(robot2);
    pre : standing(robot3);
    pre : standing(leader);
  }
}

() = teamUp() {
  java.lang.String !who = "robot3";
  robot1.act:standUp();
  "robot2".act:standUp();
  !who.act:standUp();
  act:standUp();
  act:allStanding();
  op:log("info", "everybody is standing");
}

() = delegate(Symbol ?helper) {
  ?helper.act:standUp();
  ?helper.goal:at(?helper, kitchen);
  op:log("info", "delegated to ?helper, I am ?actor");
}

() = slow(int ?ms) {
  op:log("info", "slow started");
  op:sleep(?ms);
  op:log("info", "slow done");
}

() = outer() {
  act:inner(1);
  try {
    act:inner(0);
  } catch() {
  }
  async {
    act:inner(2);
  }
}

() = inner(int ?n) {
  if (op:==(?n, 0)) {
    exit(FAIL_PRECONDITIONS, zero(n));
  }
}

// nullary predicates
() = switchLights() {
  effects : {
    success : lightsOn;
  }
  op:log("info", "switching");
}

() = needLights() {
  conditions : {
    pre : lightsOn;
  }
  op:log("info", "lights are on");
}

() = darken() {
  effects : {
    success : not(lightsOn);
  }
}

() = gated() {
  op:log("info", "gated started");
  act:pass("g");
  op:sleep(300);
  op:log("info", "gated done");
}
