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

// goes to the kitchen, then has another goal fetch the mug from there, and needs it back
() = errand() {
  act:go(kitchen);
  java.lang.Long !sub = act:submitGoal(fetched(mug));
  act:joinOnGoal(!sub, 10000);
  if (~act:querySupport(fetched(mug))) {
    op:log("info", "the fetched mug is not in this state");
    exit(FAIL);
  }
}

// reaches fetched(?thing) only from the kitchen
() = fetch(Symbol ?thing) {
  conditions : {
    pre : at(?actor, kitchen);
  }
  effects : {
    success : fetched(?thing);
  }
}

// a simulation that tries to steer goals: its own simulated one, and the first goal submitted (acting)
() = steer() {
  java.lang.Long !sub = act:submitGoal(idle());
  java.lang.Boolean !mine = act:cancelGoal(!sub);
  op:log("info", "cancel simulated: !mine");
  java.lang.Long !first = 1;
  java.lang.Boolean !real = act:cancelGoal(!first);
  op:log("info", "cancel acting: !real");
}

// runs until cancelled
() = idle() {
  while (true) {
    op:sleep(5);
  }
}
