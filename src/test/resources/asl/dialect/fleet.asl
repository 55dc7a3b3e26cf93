import edu.tufts.hrilab.fol.Predicate;
import edu.tufts.hrilab.fol.Symbol;
import java.util.List;

//a typed ?actor as first role, declarations mixed with the other items, no-space forms
() = stockShelf["?actor puts ?thing:physobj on ?shelf"](Symbol ?actor:mover, Symbol ?thing:physobj, Symbol ?shelf:area) {
    Symbol !depot = "depot:location";
    Symbol !spare= "spare_0:physobj"; //a typed constant given as a string

    conditions: {
        pre : carrying(?actor, ?thing);
        pre infer : not(full(?shelf));
    }
    effects:{
        success: on(?thing, ?shelf);
        success infer: fluent_increase(count(?shelf), 1);
        success : not(carrying(?actor, ?thing));
    }

    List !places;
    !places = op:newArrayList("edu.tufts.hrilab.fol.Symbol");
    op:add(!places, !depot);

    foreach (!place : !places) {
        op:log(info, "visiting !place");
    }
    foreach(!place: !places) {
        ?actor.act:goTo(!place);
    }

    Symbol !helper = "helper:mover";
    try {
      !helper.act:standBy("dock");
      //!helper.act:later();
    } catch () {
      op:log("warn", "!helper cannot stand by");
    }

    Symbol ?self = "self:agent";
    ?self.act:tell(operator, "placed ?thing", val(X), pattern(area(X)));
    java.lang.Long !code =-1;
    !code = act:confirm(?thing);
    if(op:==(!code, -1)){
        exit(FAIL_POSTCONDITIONS, on(?thing, ?shelf));
    }
}

() = recoverFromDrop(Predicate ?failedAction, List ?reasons, Predicate ?goal) {

  recovery: {
    failureReasons: {dropped(X,Y)}
    actionStatuses: {FAIL_PRECONDITIONS, FAIL_POSTCONDITIONS}
  }

  Symbol !other;
  !other = op:invokeMethod(?failedAction, "get", 0);
  act:clearArm(!other);
}

() = retryPolicy(Predicate ?failedAction, List ?reasons, Predicate ?goal) {
  recovery: {
    failureReasons : {policyFailed(?step)}
  }
  act:learn("?failedAction");
}

() = clearArm["stops searching and stows the arm"] (Symbol ?other) {
  ?other.act:stopSearching();
  ?other.act:restPose(carry);
}
