// Scripts that use the primitives of io.goalmanager.remote.RemoteRobot: run once with the robot in
// the Goal Manager's process and once with it attached from another JVM, and the outcomes compared.

() = holds(Symbol ?object) {
  conditions : {
    pre infer : holding(?actor, ?object);
  }
  op:log("info", "?actor holds ?object");
}

// an observer decides the pre-condition of pickUp: the second pickUp fails (docs/semantics.md#conditions)
() = tidy() {
  act:pickUp(mug);
  try {
    act:pickUp(mug);
  } catch(FAIL_PRECONDITIONS) {
    act:assertBelief(noLonger(mug));
  }
  act:holds(mug);
}

// return values of every kind that crosses the wire
() = useReturns() {
  !d = act:twice(21);
  !g = act:greet("Ann");
  !w = act:where(cup);
  act:assertBelief(doubled(!d));
  act:assertBelief(greeting(!g));
  act:assertBelief(found(!w));
}

// a primitive's exception fails the step; catch sees the same status and condition
() = survive() {
  try {
    act:explode("jammed");
  } catch(FAIL, !e) {
    act:assertBelief(caught(!e));
  }
}

// a timeout of the calling script cancels the primitive
() = slowWork() {
  timeout = 300;
  act:work(10000);
}

() = timeoutTest() {
  try {
    act:slowWork();
  } catch() {
    act:assertBelief(gaveUp(work));
  }
}
