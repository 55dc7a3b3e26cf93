// Goals that compute without blocking, next to goals that must still start (docs/goals.md, "Goals
// that compute").

() = busy() {
  while (true) {
  }
}

() = busyCounting() {
  !n = 0;
  while (true) {
    !n = op:+(!n, 1);
  }
}

() = busyWithFinally() {
  try {
    op:log("info", "busy in try");
    while (true) {
      !x = op:+(1, 1);
    }
  } finally {
    op:log("info", "busy finally ran");
  }
}

() = quick() {
  op:log("info", "quick ran");
}

() = busyReporting() {
  !n = 0;
  while (true) {
    !n = op:++(!n);
    if (op:==(!n, 20000)) {
      op:log("info", "progress");
      !n = 0;
    }
  }
}

// a wait inside Java that the Goal Manager cannot see as blocking
() = sleepInJava() {
  op:invokeStaticMethod("java.lang.Thread", "sleep", 3000);
}

// for loops that never end: an empty body, one statement, two statements
() = busyFor() {
  for (!i = 0; !i lt 1; !i += 0) {
  }
}

() = busyForCounting() {
  !n = 0;
  for (!i = 0; !i lt 1; !i += 0) {
    !n = op:+(!n, 1);
  }
}

() = busyForTwoSteps() {
  !n = 0;
  for (!i = 0; !i lt 1; !i += 0) {
    !n = op:+(!n, 1);
    !m = op:+(!n, 1);
  }
}

() = busyDoWhile() {
  do {
    !x = op:+(1, 1);
  } while (true);
}
