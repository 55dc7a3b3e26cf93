// The action life cycle (docs/semantics.md#lifecycle).

// ---------------------------------------------------------------- 1. forbidden
() = walk() {
  effects : {
    failure : walkFailed(?actor);
    always : walkTried(?actor);
  }
  op:log("info", "WRONG walking");
}

() = callForbidden() {
  try {
    act:walk();
  } catch(FAIL_FORBIDDEN, !e) {
    op:log("info", "forbidden !e");
  }
}

() = go(Symbol ?to) {
  effects : {
    success : at(?actor, ?to);
  }
  op:log("info", "going to ?to");
}

() = visitLavaAndBeach() {
  try {
    act:go(lava);
  } catch(FAIL_FORBIDDEN, !e) {
    op:log("info", "lava forbidden: !e");
  }
  act:go(beach);
}

// ---------------------------------------------------------------- 2. locks
() = move(java.lang.String ?who) {
  locks : motionLock;
  op:log("info", "begin ?who");
  op:sleep(150);
  op:log("info", "end ?who");
}

() = twoMovers() {
  !a = async {
    act:move("left");
  }
  !b = async {
    act:move("right");
  }
  join(!a);
  join(!b);
}

() = holdLock(java.lang.String ?who, int ?ms) {
  locks : sharedLock;
  op:log("info", "got ?who");
  op:sleep(?ms);
}

() = fifo() {
  !a = async {
    act:holdLock("a", 800);
  }
  op:sleep(120);
  !b = async {
    act:holdLock("b", 10);
  }
  op:sleep(120);
  !c = async {
    act:holdLock("c", 10);
  }
  op:sleep(120);
  !d = async {
    act:holdLock("d", 10);
  }
  op:sleep(120);
  !e = async {
    act:holdLock("e", 10);
  }
  join(!a);
  join(!b);
  join(!c);
  join(!d);
  join(!e);
}

() = outerLocked() {
  locks : armLock;
  op:log("info", "outer has the lock");
  act:innerLocked();
  op:log("info", "outer done");
}

() = innerLocked() {
  locks : armLock;
  op:log("info", "inner has the lock too");
}

() = lockedAndFailing() {
  locks : motionLock;
  exit(FAIL);
}

() = lockReleasedAfterFailure() {
  try {
    act:lockedAndFailing();
  } catch() {
    op:log("info", "failed holding the lock");
  }
  act:move("again");
}

// ---------------------------------------------------------------- 3. pre and obligation conditions (CNF)
() = cnf() {
  conditions : {
    pre : a(x);
    or : {
      pre : b(x);
      pre : c(x);
    }
  }
  op:log("info", "cnf holds");
}

() = obliged() {
  conditions : {
    pre : ready(?actor);
    obligation : allowed(?actor);
  }
  op:log("info", "obliged ran");
}

() = preFailsWithEffects() {
  conditions : {
    pre : key(door);
  }
  effects : {
    failure : locked(out);
    always : wrong(always);
    success : wrong(success);
  }
  op:log("info", "WRONG body");
}

// ---------------------------------------------------------------- 4. effects
() = attempt() {
  effects : {
    always : tried(?actor);
    success : done(?actor);
    failure : failedOnce(?actor);
  }
  act:checkTried();
  op:log("info", "always effect held during the body");
  exit(FAIL);
}

() = checkTried() {
  conditions : {
    pre : tried(?actor);
  }
}

() = succeed() {
  effects : {
    always : triedOk(?actor);
    success : doneOk(?actor);
    failure : wrong(failure);
  }
}

() = retractBoth() {
  effects : {
    success : not(holding(?actor, cup));
    success : ~holding(?actor, plate);
  }
}

() = orderMatters() {
  effects : {
    success : flag(one);
    success : not(flag(one));
    success : not(flag(two));
    success : flag(two);
  }
}

// a local left free, bound by the pre-condition and retracted by an effect (docs/semantics.md#values)
() = moveTo(Symbol ?destination) {
  Symbol !start;
  conditions : {
    pre : at(?actor, !start);
  }
  effects : {
    success : at(?actor, ?destination);
    success : not(at(?actor, !start));
  }
  op:log("info", "moved from !start to ?destination");
}

() = pickAnyCup() {
  Symbol !cup;
  conditions : {
    pre : cup(!cup);
  }
  effects : {
    success : picked(!cup);
  }
  op:log("info", "picked !cup");
}

// ---------------------------------------------------------------- 5. overall conditions
() = patrol() {
  conditions : {
    overall : powered(?actor);
  }
  for (!i = 0; !i lt 5; !i ++) {
    op:log("info", "step !i");
    if (op:==(!i, 2)) {
      act:cutPower();
    }
  }
}

() = cutPower() {
  effects : {
    success : not(powered(?actor));
  }
}

() = overallFromStart() {
  conditions : {
    overall : powered(?actor);
  }
  op:log("info", "WRONG ran without power");
}

() = longPrimitiveUnderOverall() {
  conditions : {
    overall : powered(?actor);
  }
  act:work(10000);
  op:log("info", "WRONG work finished");
}

() = longSleepUnderOverall() {
  conditions : {
    overall : powered(?actor);
  }
  op:sleep(10000);
  op:log("info", "WRONG sleep finished");
}

() = callDrill() {
  act:drill(10000);
}

// ---------------------------------------------------------------- 6. timeout
() = slowSleep() {
  timeout = 300;
  op:sleep(5000);
  op:log("info", "WRONG slow finished");
}

() = slowPrimitive() {
  timeout = 300;
  act:work(5000);
  op:log("info", "WRONG slow primitive finished");
}

() = fastEnough() {
  timeout = 2000;
  op:sleep(10);
  op:log("info", "fast enough");
}

// ---------------------------------------------------------------- 7. observable effects
() = flaggedNoObserver() {
  effects : {
    success true : seen(flag);
    success : unflagged(effect);
  }
  op:log("info", "body ran");
}

() = putBack(Symbol ?o) {
  effects : {
    success : on(table, ?o);
  }
  act:place(?o);
}

() = fakePutBack(Symbol ?o) {
  effects : {
    success : on(table, ?o);
    success : claimed(?o);
  }
}

() = inferOnlyEffect(Symbol ?o) {
  effects : {
    success infer : on(table, ?o);
  }
}

(java.util.List ?r) = lookForMarks(Term ?t) {
  observes : mark(?x);
  ?r = op:newArrayList();
  !what = op:invokeMethod(?t, "toString");
  if (op:==(!what, "mark(good)")) {
    !m = op:newHashMap();
    op:add(?r, !m);
  }
}

() = markGood() {
  effects : {
    success true : mark(good);
  }
}

() = markBad() {
  effects : {
    success true : mark(bad);
  }
}

() = needsObservedMark() {
  conditions : {
    pre true : mark(good);
  }
  op:log("info", "saw the good mark");
}

// ---------------------------------------------------------------- 8. nonperf on cancel
() = cancellable() {
  effects : {
    nonperf : notPerformed(?actor);
    failure : wrong(failure);
    success : wrong(success);
  }
  op:log("info", "cancellable started");
  op:sleep(10000);
}

// ---------------------------------------------------------------- more
() = visit(Symbol ?place) {
  conditions : {
    pre : reachable(?place);
  }
  op:log("info", "visiting ?place");
}

() = pickIntact(Symbol ?obj) {
  conditions : {
    pre : ~broken(?obj);
    pre : not(hidden(?obj));
  }
  op:log("info", "picked ?obj");
}

() = slowWithCleanup() {
  timeout = 200;
  try {
    op:sleep(3000);
  } finally {
    op:log("info", "cleanup after timeout");
  }
}

() = failsWithRunningChild() {
  async {
    op:sleep(300);
    op:log("info", "child finished");
  }
  exit(FAIL_PRECONDITIONS);
}

() = waitsForChildOfFailure() {
  try {
    act:failsWithRunningChild();
  } catch(FAIL_PRECONDITIONS) {
    op:log("info", "caught");
  }
}

() = overallWithAsync() {
  conditions : {
    overall : powered(?actor);
  }
  !a = async {
    op:log("info", "child sleeping");
    op:sleep(10000);
    op:log("info", "WRONG child woke");
  }
  join(!a);
}

() = obligationFails() {
  conditions : {
    obligation : permitted(?actor);
  }
  effects : {
    failure : refused(?actor);
  }
}

() = collectRed() {
  Symbol !c;
  conditions : {
    pre : cup(!c);
  }
  effects : {
    success : picked(!c);
  }
  op:log("info", "collected !c");
}

() = pourIn(Symbol ?what) {
  effects : {
    always : poured(?what);
  }
}
