// async and join (docs/semantics.md#async).

() = idAtOnce() {
  !id = async {
    op:sleep(300);
    op:log("info", "async done");
  }
  !k = op:invokeMethod(!id, "getClass");
  op:log("info", "got id of !k");
  join(!id);
  op:log("info", "joined");
}

() = snapshot() {
  !x = 1;
  !id = async {
    op:sleep(300);
    op:log("info", "inside sees !x");
    !x = 2;
    op:log("info", "inside set !x");
  }
  !x = 3;
  op:log("info", "outside set !x");
  join(!id);
  op:log("info", "outside after join !x");
}

() = loopSnapshots() {
  java.lang.Long !a;
  java.lang.Long !b;
  java.lang.Long !c;
  !i = 0;
  !a = async {
    op:sleep(100);
    op:log("info", "async !i");
  }
  !i = 1;
  !b = async {
    op:sleep(100);
    op:log("info", "async !i");
  }
  !i = 2;
  !c = async {
    op:sleep(100);
    op:log("info", "async !i");
  }
  join(!a);
  join(!b);
  join(!c);
}

() = joinTimeout() {
  ActionStatus !s;
  !id = async {
    op:sleep(600);
    op:log("info", "slow block done");
  }
  !s = join(!id, 50);
  op:log("info", "after short join !s");
  !s = join(!id);
  op:log("info", "after full join !s");
  !s = join(!id, 50);
  op:log("info", "joined again !s");
}

() = failing() {
  exit(FAIL);
}

() = joinStatuses() {
  ActionStatus !s;
  !ok = async {
    op:log("info", "ok block");
  }
  !nf = async {
    exit(FAIL_NOTFOUND);
  }
  !f = async {
    act:failing();
  }
  !pre = async {
    act:needsNothingThere();
  }
  !s = join(!ok);
  op:log("info", "ok gives !s");
  !s = join(!nf);
  op:log("info", "exit gives !s");
  !s = join(!f);
  op:log("info", "failed call gives !s");
  !s = join(!pre);
  op:log("info", "precondition gives !s");
}

() = needsNothingThere() {
  conditions : {
    pre : there(nothing);
  }
}

() = exitAndReturnInAsync() {
  ActionStatus !s;
  !a = async {
    op:log("info", "a runs");
    return;
    op:log("info", "WRONG after return");
  }
  !b = async {
    op:log("info", "b runs");
    exit(SUCCESS);
    op:log("info", "WRONG after exit");
  }
  !s = join(!a);
  op:log("info", "a gives !s");
  !s = join(!b);
  op:log("info", "b gives !s");
  op:log("info", "outer script goes on");
}

() = spawner() {
  async {
    op:sleep(300);
    op:log("info", "child done");
  }
  op:log("info", "spawner body done");
}

() = waitsForChildren() {
  act:spawner();
  op:log("info", "after spawner");
}

() = leaky() {
  async {
    op:sleep(50);
    exit(FAIL_PRECONDITIONS);
  }
  op:log("info", "leaky body done");
}

() = callsLeaky() {
  try {
    act:leaky();
  } catch(FAIL_CHILD, !e) {
    op:log("info", "caught child failure");
  }
}

() = joinedFailure() {
  !id = async {
    exit(FAIL_PRECONDITIONS);
  }
  !s = join(!id);
  op:log("info", "joined !s");
}

() = nestedAsync() {
  ActionStatus !s;
  !outer = async {
    async {
      op:sleep(500);
      op:log("info", "slow inner done");
    }
    async {
      op:log("info", "first inner");
    }
    async {
      op:log("info", "second inner");
    }
  }
  !s = join(!outer, 150);
  op:log("info", "short join !s");
  !s = join(!outer);
  op:log("info", "full join !s");
}

() = nestedFailure() {
  ActionStatus !s;
  !outer = async {
    async {
      exit(FAIL_NOTFOUND);
    }
    op:log("info", "outer block body done");
  }
  !s = join(!outer);
  op:log("info", "outer gives !s");
}

() = parallel() {
  !a = async {
    op:sleep(500);
  }
  !b = async {
    op:sleep(500);
  }
  !c = async {
    op:sleep(500);
  }
  !d = async {
    op:sleep(500);
  }
  join(!a);
  join(!b);
  join(!c);
  join(!d);
}

() = joinUnknown() {
  join(424242);
}
