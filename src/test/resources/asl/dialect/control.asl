// control elements as the DIARC documentation and libraries write them
() = countingLoops() {
    for (!i=0; !i lt 10; !i ++) {
      op:log("info", "One-by-one: !i");
    }
    for (!i=0; !i lt 10; !i +=2) {
      op:log("info", "Two-by-two: !i");
    }
    for (!i=100; !i geq 0; !i /=2) {
      op:log("info", "Half: !i");
    }
}

() = waitingForWork() {
  java.lang.Long !job;
  edu.tufts.hrilab.action.ActionStatus !status;

  !job = async {
    op:sleep(50);
    async {
      op:log("info", "inner");
    }
  }
  join(!job, 10);
  !status = join(!job, 10);
  !status = join(!job);
}

() = askAround(edu.tufts.hrilab.fol.Symbol ?other, edu.tufts.hrilab.fol.Predicate ?query) {
    edu.tufts.hrilab.fol.Predicate !answer;
    edu.tufts.hrilab.action.goal.GoalStatus !gs;
    long !goalId;

    if (?other.goal:knows(?other,?query)) {
      op:log("debug", "asked ?other");
    } elseif (goal:observe(?query)) {
      op:log("debug", "observed ?query");
    } elseif (~op:isNull(?other) && act:askAbout(?other, ?query, !answer)) {
      op:log("debug", "relayed");
    } else{
      exit(FAIL);
    }

    try {
      !goalId = act:submitGoal(?query);
      !gs = act:joinOnGoal(!goalId, 250);
      while (~op:invokeMethod(!gs, "isTerminated")) {
        !gs = act:joinOnGoal(!goalId, 250);
      }
    } catch(CANCEL) {
      act:cancelGoal(!goalId);
    } catch(FAIL) {
      op:log("debug", "failed");
    }
    if(op:isEmpty(!answer)){
        exit(FAIL, not(propertyOf(goal,found)));
    }
    while(op:!=(!answer,"none")){
        !answer = act:nextAnswer();
    }
}

() = respond["answers a request"](edu.tufts.hrilab.fol.Symbol ?speaker, edu.tufts.hrilab.fol.Predicate ?state, edu.tufts.hrilab.fol.Symbol ?priority = uninitialized, edu.tufts.hrilab.fol.Predicate ?reply = ack(okay)) {
    edu.tufts.hrilab.action.ActionStatus !actionStatus;
    edu.tufts.hrilab.fol.Predicate !why;

    try {
        act:achieve(?speaker, ?state, ?reply, ?priority);
    } catch(FAIL_OVERALLCONDITIONS, !failure) {
        !why = act:explain(?state, !failure);
        act:say(?speaker, cannot(continue(?state)), direct);
    } catch(FAIL_OBLIGATIONS, !failure) {
        act:say(?speaker, shouldnot(?state), direct);
        return;
    } catch(!failure) {
        !actionStatus = act:statusOf(?state);
        exit(!actionStatus, !failure);
    }
    goal:handled(?actor, ?speaker, ?state);
}
