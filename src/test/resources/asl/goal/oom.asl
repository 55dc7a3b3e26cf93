// Goals that exhaust the heap, run in a child JVM with a small -Xmx (cli.OutOfMemoryTest).

// every element is a new object: the list ends up holding nearly the whole heap
() = grow() {
  !l = op:newArrayList();
  while (true) {
    !e = op:newArrayList();
    op:add(!l, !e);
  }
}

// the list is also an argument of the call below: the goal's context tree refers to it
() = growViaArgument() {
  !l = op:newArrayList();
  act:fill(!l);
}

() = fill(java.util.List ?l) {
  while (true) {
    !e = op:newHashMap();
    op:add(?l, !e);
  }
}

// about 20 MB: fails with -Xmx64m when a failed goal's list is still reachable
() = fillTo(int ?n) {
  !l = op:newArrayList();
  for (!i = 0; !i lt ?n; !i ++) {
    op:add(!l, !i);
  }
  !s = op:size(!l);
  op:log("info", "filled !s");
}

() = busy() {
  while (true) {
  }
}

() = quick() {
  op:log("info", "quick ran");
}
