// An observer script is bound to what it is asked to observe, and its bindings bind the caller's
// variables.
() = observesThings() {
    Symbol !x;
    if (obs:touching(cup)) {
        op:log("info", "cup seen");
    }
    if (~obs:touching(plate)) {
        op:log("info", "plate not seen");
    }
    if (obs:touching(!x)) {
        op:log("info", "touching !x");
    }
}

() = pickTouched(Symbol ?thing) {
    conditions : {
        pre obs : touching(?thing);
    }
    op:log("info", "picked ?thing");
}

(java.util.List ?found) = touchSensor(Predicate ?query) {
    Symbol !what;
    observes : touching(!what);
    java.util.Map !b = op:newHashMap("edu.tufts.hrilab.fol.Variable", "edu.tufts.hrilab.fol.Symbol");
    ?found = op:newArrayList("java.util.Map");
    if (op:isVariable(!what)) {
        op:put(!b, !what, cup);
        op:add(?found, !b);
    } elseif (op:equalsValue(!what, cup)) {
        op:add(?found, !b);
    }
    op:log("info", "asked about ?query: !what");
}
