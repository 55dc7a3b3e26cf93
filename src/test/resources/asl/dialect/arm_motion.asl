// DIARC-style manipulation script: full DIARC package names, doc comments, typed roles with
// defaults, primitive local types, negative numbers, bare-name arguments and operator symbols.
import edu.tufts.hrilab.fol.Symbol;
import edu.tufts.hrilab.fol.Predicate;

/**
 * ?actor lifts its ?gripper by ?height metres (the object must already be held)
 */
() = liftHeld(Symbol ?item, Symbol ?gripper = gripper, double ?height = 0.2) {
    conditions : {
      pre : holding(?actor,?item,?gripper);
    }

    op:log("debug", "lifting ?item with ?gripper");
    act:shiftGripper(raise, ?gripper, ?height);
}

/**
 * ?actor shifts ?gripper one step in ?way.
 */
() = shiftGripper(Symbol ?way, Symbol ?gripper = gripper, double ?height = 0.2) {
    double !down;
    float !grip = 0.0f;
    long !started;
    int !steps;
    edu.tufts.hrilab.fol.Predicate !failCond; // explained when the direction is unknown

    !down = op:*(?height, -1.0);
    !steps = op:-(10, 4);

    if (op:equals(?way, raise)) {
      op:log("debug", "raising by ?height");
    } elseif (op:equals(?way, lower)) {
      op:log("debug", "lowering by !down");
    } elseif (op:==(!steps, -3)) {
      op:log(debug, "never");
    } else {
      op:log("error", "cannot move ?gripper ?way");
      exit(FAIL, unknownDirection(?way));
    }
    act:closeGripper(?gripper, !grip);
}

() = pointAt(Symbol ?target:physobj, Symbol ?gripper:arm = arm) {
    java.lang.Long !id;

    conditions : {
      pre infer : sees(?actor,?target);
    }
    effects : {
      success : pointedAt(?actor, ?target);
      success infer : not(touching(?actor,?target));
    }

    act:locate(?target, !id);
    if (act:aimAt(?gripper, ?target)) {
      op:sleep(3000);
      act:restPose(true);
    } else {
      exit(FAIL, not(find(?actor, path)));
    }
}

// an explicit ?actor as first role means the same as the implicit one
() = handTo(Symbol ?actor, Symbol ?receiver, Symbol ?item) {
    Symbol !gripper;
    conditions : {
      pre : holding(?actor,?item,!gripper);
    }
    effects : {
      success : not(has(?actor,?item));
      success : has(?receiver,?item);
    }
    ?receiver.act:takeFrom(?actor, ?item);
    act:openGripper(!gripper, 1.0);
}
