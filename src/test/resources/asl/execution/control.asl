// Control flow: if/elseif/else, while, do-while, for, foreach, && || ~, true/false.

() = branch(int ?v) {
  if (op:lt(?v, 10)) {
    op:log("info", "low ?v");
  } elseif (op:le(?v, 100)) {
    op:log("info", "mid ?v");
  } elseif (op:lt(?v, 1000)) {
    op:log("info", "high ?v");
  } else {
    op:log("info", "huge ?v");
  }
  op:log("info", "after ?v");
}

() = ifWithoutElse(int ?v) {
  if (op:gt(?v, 0)) {
    op:log("info", "positive");
  }
  op:log("info", "end");
}

() = whileCount(int ?n) {
  !i = 0;
  while (op:lt(!i, ?n)) {
    op:log("info", "w!i");
    !i = op:++(!i);
  }
  op:log("info", "while done !i");
}

() = doWhileCount(int ?n) {
  !i = 0;
  do {
    op:log("info", "d!i");
    !i = op:++(!i);
  } while (op:lt(!i, ?n));
  op:log("info", "do done !i");
}

() = forPlusPlus() {
  for (!i = 0; !i lt 4; !i ++) {
    op:log("info", "i=!i");
  }
}

() = forMinusMinus() {
  for (!i = 3; !i ge 0; !i --) {
    op:log("info", "i=!i");
  }
}

() = forPlusEq() {
  for (!i = 0; !i le 9; !i += 3) {
    op:log("info", "i=!i");
  }
}

() = forMinusEq() {
  for (!i = 10; !i gt 0; !i -= 4) {
    op:log("info", "i=!i");
  }
}

() = forTimesEq() {
  for (!i = 1; !i leq 30; !i *= 3) {
    op:log("info", "i=!i");
  }
}

() = forDivEq() {
  for (!i = 100; !i geq 1; !i /= 2) {
    op:log("info", "i=!i");
  }
}

() = forNotEqual() {
  for (!i = 0; !i != 3; !i ++) {
    op:log("info", "i=!i");
  }
}

() = forEqual() {
  for (!i = 5; !i == 5; !i ++) {
    op:log("info", "i=!i");
  }
  op:log("info", "after !i");
}

() = forSymbols() {
  for (!i = 0; !i < 2; !i ++) {
    op:log("info", "a!i");
  }
  for (!j = 0; !j <= 2; !j ++) {
    op:log("info", "b!j");
  }
  for (!k = 2; !k > 0; !k --) {
    op:log("info", "c!k");
  }
  for (!m = 2; !m >= 1; !m --) {
    op:log("info", "d!m");
  }
}

() = forNeverRuns() {
  for (!i = 5; !i lt 5; !i ++) {
    op:log("info", "never");
  }
  op:log("info", "skipped");
}

() = forIntArithmetic() {
  for (!i = 7; !i gt 0; !i /= 2) {
    !sum = op:+(!i, 0);
    op:log("info", "!i as double !sum");
  }
}

() = foreachList() {
  !list = op:newArrayList("java.lang.String");
  op:add(!list, "x");
  op:add(!list, "y");
  op:add(!list, "z");
  foreach (!e : !list) {
    op:log("info", "item !e");
  }
}

() = foreachSet() {
  !set = op:newHashSet("java.lang.Integer");
  op:add(!set, 1);
  op:add(!set, 2);
  op:add(!set, 3);
  op:add(!set, 2);
  foreach (!e : !set) {
    op:log("info", "member !e");
  }
}

() = foreachMap() {
  !map = op:newHashMap("java.lang.String", "java.lang.Integer");
  op:put(!map, "a", 1);
  op:put(!map, "b", 2);
  foreach (!e : !map) {
    !k = op:invokeMethod(!e, "getKey");
    !v = op:invokeMethod(!e, "getValue");
    op:log("info", "entry !k -> !v");
  }
  !entries = op:entrySet(!map);
  foreach (!e : !entries) {
    op:log("info", "set entry !e");
  }
}

() = foreachArray() {
  !arr = op:invokeMethod("p,q,r", "split", ",");
  foreach (!e : !arr) {
    op:log("info", "part !e");
  }
}

() = foreachEmpty() {
  !list = op:newArrayList("java.lang.String");
  foreach (!e : !list) {
    op:log("info", "never");
  }
  op:log("info", "empty done");
}

(java.lang.Boolean ?r) = mark(java.lang.String ?what, java.lang.Boolean ?value) {
  op:log("info", "ran ?what");
  ?r = ?value;
}

() = noResult() {
  op:log("info", "noResult ran");
}

() = failing() {
  op:log("info", "failing ran");
  exit(FAIL);
}

() = shortCircuit() {
  if (act:mark("L1", false) && act:mark("R1", true)) {
    op:log("info", "WRONG and");
  }
  if (act:mark("L2", true) || act:mark("R2", true)) {
    op:log("info", "or true");
  }
  if (act:mark("L3", true) && act:mark("R3", true)) {
    op:log("info", "and true");
  }
  if (act:mark("L4", false) || act:mark("R4", false)) {
    op:log("info", "WRONG or");
  } else {
    op:log("info", "or false");
  }
  if (act:mark("A", true) && act:mark("B", false) && act:mark("C", true)) {
    op:log("info", "WRONG chain");
  }
}

() = notAndLiterals() {
  if (true) {
    op:log("info", "true is true");
  }
  if (false) {
    op:log("info", "WRONG false");
  }
  if (~false) {
    op:log("info", "not false");
  }
  if (~true) {
    op:log("info", "WRONG not true");
  }
  if (~op:lt(5, 3)) {
    op:log("info", "not lt");
  }
  if (~~true) {
    op:log("info", "double negation");
  }
  if (~(false || false)) {
    op:log("info", "not of group");
  }
  if (act:noResult()) {
    op:log("info", "void step is true");
  }
  !b = false;
  if (!b) {
    op:log("info", "WRONG variable false");
  } else {
    op:log("info", "variable false");
  }
}

() = failingConditions() {
  if (act:failing()) {
    op:log("info", "WRONG if");
  } elseif (act:doesNotExist(1)) {
    op:log("info", "WRONG elseif");
  } else {
    op:log("info", "if fell through");
  }
  while (act:failing()) {
    op:log("info", "WRONG while");
  }
  op:log("info", "while skipped");
  if (act:failing() && true) {
    op:log("info", "WRONG and");
  }
  if (act:failing() || true) {
    op:log("info", "or recovered");
  }
  if (~act:failing()) {
    op:log("info", "not of failure");
  }
  if (~op:noSuchOperator(1)) {
    op:log("info", "not of missing op");
  }
  op:log("info", "script went on");
}

() = doWhileFailingCondition() {
  do {
    op:log("info", "body once");
  } while (act:failing());
  op:log("info", "do done");
}

() = nested() {
  !names = op:newArrayList("java.lang.String");
  op:add(!names, "a");
  op:add(!names, "b");
  for (!i = 0; !i lt 2; !i ++) {
    foreach (!e : !names) {
      if (op:==(!e, "b")) {
        op:log("info", "!i-b");
      } else {
        op:log("info", "!i-other");
      }
    }
  }
}

() = forCallUpdate() {
  for (!i = 0; !i lt 10; !i = op:+(!i, 4)) {
    op:log("info", "i=!i");
  }
}

() = forVariableBound(int ?n) {
  for (!i = 0; !i lt ?n; !i ++) {
    op:log("info", "i=!i");
  }
}

() = forBodyChangesVariable() {
  for (!i = 0; !i lt 10; !i ++) {
    op:log("info", "i=!i");
    !i = op:++(!i);
  }
}

() = whileTrueWithReturn() {
  !n = 0;
  while (true) {
    !n = op:++(!n);
    if (op:ge(!n, 3)) {
      op:log("info", "returning at !n");
      return;
    }
  }
  op:log("info", "WRONG after loop");
}
