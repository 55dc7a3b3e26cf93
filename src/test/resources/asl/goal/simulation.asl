// Scripts run for real and in simulation.

() = go(Symbol ?to) {
  conditions : {
    pre : at(?actor, !from);
  }
  effects : {
    success : at(?actor, ?to);
    success : not(at(?actor, !from));
  }
  op:log("info", "going from !from to ?to");
}

() = tidy() {
  act:pickUp(mug);
  !n = act:twice(21);
  op:log("info", "twice gave !n");
  act:go(kitchen);
}

() = flagged() {
  effects : {
    success true : seen(flag);
  }
}

() = useWork() {
  act:work(5000);
  op:log("info", "work done");
}
