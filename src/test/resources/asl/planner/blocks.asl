// Blocks world for the planner: one arm (the actor) moves blocks between the table and towers.
// No action reaches a tower of several blocks by itself: goals such as
// and(on(a,b),on(b,c)) need a plan.

() = pickup(Symbol ?x:block) {
  conditions : {
    pre : clear(?x);
    pre : ontable(?x);
    pre : handempty(?actor);
  }
  effects : {
    success : holding(?actor, ?x);
    success : not(ontable(?x));
    success : not(clear(?x));
    success : not(handempty(?actor));
  }
  op:log("info", "pickup ?x");
}

() = putdown(Symbol ?x:block) {
  conditions : {
    pre : holding(?actor, ?x);
  }
  effects : {
    success : ontable(?x);
    success : clear(?x);
    success : handempty(?actor);
    success : not(holding(?actor, ?x));
  }
  op:log("info", "putdown ?x");
}

() = stack(Symbol ?x:block, Symbol ?y:block) {
  conditions : {
    pre : holding(?actor, ?x);
    pre : clear(?y);
  }
  effects : {
    success : on(?x, ?y);
    success : clear(?x);
    success : handempty(?actor);
    success : not(holding(?actor, ?x));
    success : not(clear(?y));
  }
  op:log("info", "stack ?x on ?y");
}

() = unstack(Symbol ?x:block, Symbol ?y:block) {
  conditions : {
    pre : on(?x, ?y);
    pre : clear(?x);
    pre : handempty(?actor);
  }
  effects : {
    success : holding(?actor, ?x);
    success : clear(?y);
    success : not(on(?x, ?y));
    success : not(clear(?x));
    success : not(handempty(?actor));
  }
  op:log("info", "unstack ?x from ?y");
}
