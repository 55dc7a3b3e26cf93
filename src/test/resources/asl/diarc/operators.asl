// DIARC's FOL operators and fol/Factory.
() = folOperators() {
    Predicate !p = op:createPredicate("at(robot:agent,X,kitchen)");
    !name = op:getName(!p);
    !n = op:size(!p);
    !first = op:getArg(!p, 0);
    !second = op:getArg(!p, 1);
    !args = op:getArgs(!p);
    !vars = op:getVars(!p);
    op:log("info", "!name !n !first !args !vars");
    if (op:equalsValue(!first, robot) && ~op:equalsValue(!first, kitchen)) {
        op:log("info", "equalsValue ignores semantic types");
    }
    if (op:isVariable(!second) && ~op:isVariable(!first)) {
        op:log("info", "isVariable");
    }
}

() = factoryOperators() {
    !s = op:createSymbol("cup:physobj");
    !s2 = op:createSymbol("mug", "physobj");
    !s3 = op:createSymbol("\"two words\"");
    !v = op:createVariable("?x");
    !v2 = op:createVariable("Y", "location");
    op:log("info", "symbols !s !s2 !s3 variables !v !v2");
    !f1 = op:createFOL("on(a,b)");
    !f2 = op:createFOL("Z");
    !f3 = op:createFOL("cup");
    op:log("info", "fol !f1 !f2 !f3");
    !q = op:createPredicate("on", "a", "B");
    !r = op:createPredicate("on", !s, !s2);
    java.util.List !list = op:newArrayList("edu.tufts.hrilab.fol.Symbol");
    op:add(!list, !s);
    !r2 = op:createPredicate("near", !list);
    op:log("info", "predicates !q !r !r2");
    !np = op:createNegatedPredicate(!q);
    !npp = op:createNegatedPredicate(!np);
    !n2 = op:createNegatedPredicate("on", !s, !s2);
    !n3 = op:createNegatedPredicate("near", !list);
    op:log("info", "negated !np !npp !n2 !n3");
}

() = notAVariable() {
    !v = op:createVariable("cup");
}
