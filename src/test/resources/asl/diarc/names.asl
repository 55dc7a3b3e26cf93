// DIARC's core class names, also as strings, are this Goal Manager's types; a Justification is a
// truth value with its reasons.
import edu.tufts.hrilab.fol.Predicate;
import edu.tufts.hrilab.action.justification.Justification;

() = classNamesAsStrings() {
    Predicate !p = op:invokeStaticMethod("edu.tufts.hrilab.fol.Factory", "createPredicate", "text(Y)");
    edu.tufts.hrilab.fol.Variable !v = op:newObject("edu.tufts.hrilab.fol.Variable", "X");
    edu.tufts.hrilab.fol.Term !t = op:newObject("edu.tufts.hrilab.fol.Term", "pair", !v, !v);
    java.util.Map !m = op:newHashMap("edu.tufts.hrilab.fol.Variable", "edu.tufts.hrilab.fol.Symbol");
    Justification !j = op:newObject("edu.tufts.hrilab.action.justification.ConditionJustification", false, !p);
    !isVar = op:invokeStaticMethod("edu.tufts.hrilab.action.util.Utilities", "isScriptVariable", !v);
    edu.tufts.hrilab.fol.Variable !local = op:invokeStaticMethod("edu.tufts.hrilab.fol.Factory", "createVariable", "\!mine");
    !isLocal = op:invokeStaticMethod("edu.tufts.hrilab.action.util.Utilities", "isScriptVariable", !local);
    op:log("info", "!p !v !t !j !isVar !isLocal");
    !c = op:invokeMethod(!p, "getClass");
    op:log("info", "!c");
    !c = op:invokeMethod(!j, "getClass");
    op:log("info", "!c");
}

() = justificationsAreTruthValues() {
    if (~tsc:tsc_justification_true()) {
        exit(FAIL);
    }
    if (tsc:tsc_justification_false()) {
        exit(FAIL);
    }
    if (~act:act_justification_true()) {
        exit(FAIL);
    }
    if (act:act_justification_false()) {
        exit(FAIL);
    }
    Justification !j = tsc:tsc4();
    !value = op:invokeMethod(!j, "getValue");
    !conditions = op:invokeMethod(!j, "getPredicates");
    op:log("info", "!j !value !conditions");
}

() = exitsWithAJustification() {
    Predicate !door = op:createPredicate("open(door)");
    Justification !j = op:newObject("edu.tufts.hrilab.action.justification.ConditionJustification", false, !door);
    op:invokeMethod(!j, "setStep", !door);
    exit(FAIL_POSTCONDITIONS, !j);
}

() = catchesIntoAJustification() {
    Justification !why;
    try {
        act:exitsWithAJustification();
    } catch (FAIL_POSTCONDITIONS, !why) {
        !reasons = op:invokeMethod(!why, "getFailureReason");
        op:log("info", "caught !why, because !reasons");
    }
    try {
        act:exitsWithAJustification();
    } catch (!plain) {
        op:log("info", "an undeclared catch variable holds the condition: !plain");
    }
}
