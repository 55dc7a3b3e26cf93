// Every construct of ASL, once or more. Loaded by AslLoaderTest and AslWriterRoundTripTest.
/* Block comments may span
   several lines. */
import java.util.List;
import java.lang.String as Text;
import edu.tufts.hrilab.fol.Predicate;
import com.action.ActionStatus;

// DIARC's documented template: return role with default, description, settings, CNF conditions, effects, locks
(java.lang.String ?result = "def") = template["a template with \"quotes\""](Symbol ?first, int ?count = 3, Symbol ?obj:physobj, double ?speed = 0.5, Symbol bare) {
    benefit = 4.0;
    cost = 3;
    minurg = 0.6;
    maxurg = 0.7;
    timeout = 2500;

    conditions : {
        pre : ready(?actor);
        or : {
            pre false : notObservable(?first);
            pre true : observable(?first);
            pre : either(?first);
        }
        pre obs : seen(?obj);
        pre infer : known(?obj);
        overall : holding(?actor, ?obj);
        or : {
            overall obs : a();
            overall infer : b();
        }
        obligation : allowed(?actor, ?first);
        pre : ~broken(?obj);
        pre : not(busy(?actor));
    }
    effects : {
        always : started(?actor);
        always false : sideNote(?actor);
        success : done(?actor, ?first);
        success true : moved(?obj);
        success obs : placed(?obj, table);
        success infer : believed(?obj);
        failure : failed(?actor);
        nonperf : skipped(?actor);
        success : ~on(?obj, table);
    }
    locks : motionLock, armLock;
    observes : sees(?actor, ?obj);

    op:log("info", "template ran with ?first and ?count");
    ?result = op:newObject("java.lang.String", "xyz");
}

() = observer(Term ?query) {
    observes : on(?x, table), under(?x, table);
    java.util.List !found = op:newArrayList("java.util.Map");
}

() = interrupts() {
    onInterrupt : {
        cancel : act:stopMoving();
        suspend : tsc:pauseMotion(1, "slow");
        resume : reset;
    }
    recovery : {
        failureReasons : {grasping(X, Y, Z), failedPolicy(?actor)}
        actionStatuses : {FAIL_PRECONDITIONS, FAIL_POSTCONDITIONS};
        goals : {}
    }
    op:sleep(10);
}

() = resumer() {
    onInterrupt : {
        resume : ?actor.goal:at(?actor, home);
        cancel : robot1.act:stopMoving();
    }
    op:sleep(1);
}

// statements: declarations, assignments, control flow
(Symbol ?out, java.lang.Integer ?n) = statements(Symbol ?who, java.util.List ?items, Predicate ?state) {
    java.lang.Integer !i;
    Text !greeting = "hello ?who, \?who stays, \\ and \" and \!x";
    java.lang.Long !big = 3l;
    java.lang.Float !f = 2.5f;
    java.lang.Double !d = 2.0d;
    java.lang.Double !e = 1e3;
    java.lang.Double !neg = -0.25;
    java.lang.Integer !minus = -7;
    java.lang.Boolean !yes = true;
    java.lang.Boolean !no = false;
    Symbol !sym = mug;
    Symbol !typed = cup:physobj;
    Symbol !cls = java.lang.Integer;
    Predicate !p = goal(mostRecent);
    Predicate !np = ~on(?who, table);
    Predicate !z = none();
    Symbol !fromCall = op:newObject("io.goalmanager.fol.Symbol", "x");
    ActionStatus !status;
    java.lang.Long !async;
    int[] !array;
    java.util.Map<java.lang.String, java.util.List<Symbol>> !generic;
    Symbol ?scratch = "s:t";

    !undeclared = 5;
    !copy = !big;
    (!a, !b) = act:twoValues(?who);
    (!single) = act:oneValue();
    ?out = act:oneValue();
    ?n = op:+(1, 2);

    if (op:gt(?n, 0)) {
        op:log("info", "positive");
    } elseif (op:lt(?n, -10) || op:gt(?n, 10) && ~op:==(?n, 5)) {
        op:log("info", "big");
    } elseif (true) {
        op:log("info", "true");
    } elseif (~(false || !yes)) {
        op:log("info", "nested");
    } else {
        op:log("info", "other");
    }

    while (op:lt(!i, 10)) {
        !i = op:++(!i);
    }
    do {
        !i = op:--(!i);
    } while (op:gt(!i, 0));

    for (!k = 0; !k lt 10; !k++) { op:log("debug", "!k"); }
    for (!k = 10; !k gt 0; !k--) { op:log("debug", "!k"); }
    for (!k = 0; !k le 10; !k += 2) { }
    for (!k = 0; !k leq 10; !k -= 2) { }
    for (!k = 1; !k ge 100; !k *= 2) { }
    for (!k = 100; !k geq 0; !k /= 2) { }
    for (!k = 0; !k < 3; !k = op:+(!k, 1)) { }
    for (!k = 0; !k <= 3; !k++) { }
    for (!k = 3; !k > 0; !k--) { }
    for (!k = 3; !k >= 0; !k--) { }
    for (!k = 0; !k == 0; !k++) { }
    for (!k = 0; !k != 3; !k++) { }
    for (!k; !k lt ?n; !k++) { }

    foreach (!item : ?items) {
        op:log("info", "item !item");
    }

    try {
        act:walkForward();
    } catch (FAIL_PRECONDITIONS, !error) {
        exit(FAIL_PRECONDITIONS, !error);
    } catch (CANCEL) {
        op:log("info", "cancelled");
    } catch (!other) {
        exit(FAIL, not(walked(?actor)));
    } catch () {
        exit();
    } finally {
        op:log("info", "finally");
    }
    try {
        act:risky();
    } finally {
        exit(SUCCESS);
    }

    !async = async {
        op:sleep(5);
        async {
            op:sleep(1);
        }
    }
    async {
        op:log("info", "fire and forget");
    }
    ActionStatus !joined = join(!async);
    !status = join(!async, 1000);
    join(!async);
    join(!async, 10);
    !status = join(!async);
    java.lang.Long !id2 = async {
        op:sleep(1);
    };

    // every call kind and actor prefix
    act:plain();
    ?actor.act:plain();
    ?who.act:plain(1, 2.5, "x", mug, ?who, on(a, b), true);
    !fromCall.act:plain();
    robot1.act:plain();
    "robot two".act:plain();
    tsc:directPrimitive(?who);
    ?who.tsc:directPrimitive(?who);
    goal:at(?actor, kitchen);
    ?who.goal:at(?who, !free);
    state:at(?actor, hall);
    obs:on(!thing, table);
    ?who.obs:on(!thing2, table);
    goal:?state;
    act:noParens;
    op:log(debug, "bare level");

    // operator symbols as names
    !r = op:-(5, 2);
    !r = op:*(5, 2);
    !r = op:/(5, 2);
    !r = op:%(5, 2);
    !r = op:!=(5, 2);
    !r = op:!(true);
    !r = op:||(true, false);
    !r = op:ge(5, 2);
    !r = op:le(5, 2);

    if (!yes) {
        return;
    }
    exit(FAIL);
    exit(!status, !p);
}
