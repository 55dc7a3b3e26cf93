// act:assertRule adds a rule to the belief, as DIARC's belief does.
() = learnsRules() {
    Predicate !head = op:createPredicate("tired(X)");
    java.util.List !body = op:newArrayList("edu.tufts.hrilab.fol.Term");
    Predicate !b1 = op:createPredicate("walked(X,far)");
    op:add(!body, !b1);
    act:assertRule(!head, !body);
    act:assertBelief(walked(?actor, far));
    if (act:querySupport(tired(?actor))) {
        op:log("info", "?actor is tired");
    }
    !head = op:createPredicate("rested(bob)");
    op:clear(!body);
    !b1 = op:createPredicate("slept(bob)");
    op:add(!body, !b1);
    act:assertRule(!head, !body);
    if (~act:querySupport(rested(bob))) {
        op:log("info", "not rested before sleeping");
    }
    act:assertBelief(slept(bob));
    if (act:querySupport(rested(bob))) {
        op:log("info", "bob rested");
    }
}
