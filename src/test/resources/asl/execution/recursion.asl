// Recursion (docs/semantics.md#recursion): deep recursion works, beyond the limit it fails cleanly.

() = countdown(int ?n) {
  if (op:gt(?n, 0)) {
    !m = op:--(?n);
    act:countdown(!m);
  } else {
    op:log("info", "lift off");
  }
}

(int ?r) = sum(int ?n) {
  ?r = 0;
  if (op:gt(?n, 0)) {
    !m = op:--(?n);
    !s = act:sum(!m);
    ?r = op:+(!s, ?n);
  }
}

() = sumTo(int ?n) {
  int !total = act:sum(?n);
  op:log("info", "total !total");
}

() = tooDeepCaught(int ?n) {
  try {
    act:countdown(?n);
  } catch(FAIL, !e) {
    op:log("info", "caught !e");
  }
  op:log("info", "still running");
}

() = ping(int ?n) {
  if (op:gt(?n, 0)) {
    !m = op:--(?n);
    act:pong(!m);
  } else {
    op:log("info", "ping done");
  }
}

() = pong(int ?n) {
  act:ping(?n);
}
