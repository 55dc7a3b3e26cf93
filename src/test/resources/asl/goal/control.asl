// Cancel, suspend and resume of goals (docs/semantics.md#goal-control).

() = steps(int ?n) {
  for (!i = 0; !i lt ?n; !i ++) {
    op:log("info", "step !i");
    op:sleep(40);
  }
  op:log("info", "steps done");
}

() = sleepWithFinally() {
  try {
    op:log("info", "sleeping");
    op:sleep(10000);
    op:log("info", "WRONG woke up");
  } catch() {
    op:log("info", "WRONG catch() took the cancel");
  } finally {
    op:log("info", "finally ran");
  }
  op:log("info", "WRONG after try");
}

() = nestedFinally() {
  try {
    act:sleepWithFinally();
  } finally {
    op:log("info", "outer finally ran");
  }
}

() = firstStepLogs() {
  op:log("info", "WRONG started");
  op:sleep(5000);
}

() = spin() {
  while (true) {
    !x = op:+(1, 1);
  }
}

() = quick() {
  op:log("info", "quick ran");
}

() = workThenLog() {
  act:work(400);
  op:log("info", "after work");
}

() = longWork() {
  act:work(10000);
}

() = hooked() {
  onInterrupt : {
    cancel : act:onCancel();
    suspend : act:onSuspend();
    resume : act:onResume();
  }
  for (!i = 0; !i lt 10; !i ++) {
    op:log("info", "hooked step !i");
    op:sleep(40);
  }
}

() = callsHooked() {
  act:hooked();
}

() = onCancel() {
  op:log("info", "cancel hook");
}

() = onSuspend() {
  op:log("info", "suspend hook");
}

() = onResume() {
  op:log("info", "resume hook");
}

() = asyncSleepers() {
  !a = async {
    op:sleep(10000);
    op:log("info", "WRONG async a finished");
  }
  !b = async {
    op:sleep(10000);
    op:log("info", "WRONG async b finished");
  }
  op:log("info", "asyncs started");
  join(!a);
  join(!b);
}

() = holdLock(int ?ms) {
  locks : door;
  op:log("info", "holding door");
  op:sleep(?ms);
  op:log("info", "released door");
}

() = waitLock() {
  op:log("info", "waiting for door");
  act:holdLock(10);
  op:log("info", "WRONG got door");
}

() = longFinally() {
  try {
    op:log("info", "working");
    op:sleep(10000);
  } finally {
    op:log("info", "finally begins");
    op:sleep(300);
    op:log("info", "finally ends");
  }
}

() = asyncSteps() {
  !a = async {
    for (!i = 0; !i lt 8; !i ++) {
      op:log("info", "a!i");
      op:sleep(30);
    }
  }
  !b = async {
    for (!i = 0; !i lt 8; !i ++) {
      op:log("info", "b!i");
      op:sleep(30);
    }
  }
  join(!a);
  join(!b);
  op:log("info", "both done");
}

// gated versions: the test opens the gate once it has done what it wanted to do at that point
() = gatedSteps(int ?n) {
  for (!i = 0; !i lt ?n; !i ++) {
    op:log("info", "step !i");
    if (op:==(!i, 2)) {
      act:pass("g");
    }
  }
  op:log("info", "steps done");
}

() = gatedHooked() {
  onInterrupt : {
    cancel : act:onCancel();
    suspend : act:onSuspend();
    resume : act:onResume();
  }
  for (!i = 0; !i lt 10; !i ++) {
    op:log("info", "hooked step !i");
    if (op:==(!i, 1)) {
      act:pass("g1");
    }
    if (op:==(!i, 4)) {
      act:pass("g4");
    }
  }
}

() = callsGatedHooked() {
  act:gatedHooked();
}

() = gatedAsyncSteps() {
  !a = async {
    for (!i = 0; !i lt 6; !i ++) {
      op:log("info", "a!i");
      if (op:==(!i, 2)) {
        act:pass("a");
      }
    }
  }
  !b = async {
    for (!i = 0; !i lt 6; !i ++) {
      op:log("info", "b!i");
      if (op:==(!i, 2)) {
        act:pass("b");
      }
    }
  }
  join(!a);
  join(!b);
  op:log("info", "both done");
}

() = gatedLock() {
  locks : door;
  op:log("info", "holding door");
  act:pass("door");
  op:log("info", "released door");
}

() = gatedWorkThenLog() {
  act:pass("work");
  op:log("info", "after work");
}
