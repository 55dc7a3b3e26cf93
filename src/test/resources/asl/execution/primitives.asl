// Scripts that call the primitives of the test components.

() = greetings() {
  !g = act:greet("Ann");
  op:log("info", "!g");
  !h = robot1.act:greet("Bob");
  op:log("info", "!h");
  !t = act:twice(4);
  op:log("info", "twice !t");
}

() = colorOf(Symbol ?o) {
  Symbol !c;
  conditions : {
    pre : color(?o, !c);
  }
  op:log("info", "?o is !c");
}

() = pickTwice() {
  act:pickUp(mug);
  try {
    act:pickUp(mug);
  } catch(FAIL_PRECONDITIONS, !e) {
    op:log("info", "second pick: !e");
  }
}

() = viaTsc() {
  tsc:pickUp(cup);
  !r = tsc:twice(5);
  op:log("info", "tsc twice !r");
}

() = tscMissing() {
  tsc:noSuchMethod(1);
}

() = timedStubborn() {
  timeout = 200;
  act:stubbornWork(1500);
}

() = quick() {
  op:log("info", "quick");
}

() = waveAll() {
  act:wave();
  robot1.act:wave();
  robot2.act:wave();
  !a = robot1.act:whoAmI();
  !b = act:whoAmI();
  op:log("info", "robot1 uses !a, self uses !b");
}

() = waveSelf() {
  act:wave();
}

() = observeInScript() {
  if (obs:on(table, mug)) {
    op:log("info", "mug seen");
  }
  if (obs:on(table, cup)) {
    op:log("info", "WRONG cup seen");
  } else {
    op:log("info", "no cup");
  }
  Symbol !what;
  obs:on(table, !what);
  op:log("info", "first thing seen: !what");
}

() = observeUnobservable() {
  try {
    obs:flying(pig);
  } catch(FAIL_NOTFOUND, !e) {
    op:log("info", "nobody observes flying: !e");
  }
}

() = inspectThing() {
  effects : {
    success : inspected(thing);
  }
  op:log("info", "body done");
}

() = handleFragile() {
  conditions : {
    pre : fragile(glass);
  }
  op:log("info", "WRONG handled");
}

() = ensureGone(Symbol ?o) {
  conditions : {
    pre : ~on(table, ?o);
  }
  op:log("info", "?o is not on the table");
}
