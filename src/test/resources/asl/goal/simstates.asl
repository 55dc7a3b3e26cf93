// Simulated goals whose copies the goal layer keeps or releases (SimulatedStateRetentionTest).

() = visit(Symbol ?place) {
  effects : {
    success : visited(?place);
  }
  op:log("info", "visiting ?place");
}

// runs until go(now) holds in the state it acts on, then notes that it went on
() = waitForGo() {
  while (~act:querySupport(go(now))) {
    op:sleep(5);
  }
  act:assertBelief(went(now));
}

// an overall condition watched, an async block and a nested call: what a copy could be held by
() = busyVisit(Symbol ?place) {
  conditions : {
    overall : ~blocked(?place);
  }
  effects : {
    success : visited(?place);
  }
  java.lang.Long !job = async { act:assertBelief(scanned(?place)); };
  join(!job);
  act:visit(?place);
}
