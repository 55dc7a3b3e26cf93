// The op: library: arithmetic, comparison, logic, random, log, Java calls, collections.

() = arithmetic() {
  !a = op:+(2, 3);
  !b = op:-(2, 3);
  !c = op:*(2, 3);
  !d = op:/(7, 2);
  !e = op:%(7, 2);
  op:log("info", "!a !b !c !d !e");
  !ca = op:invokeMethod(!a, "getClass");
  op:log("info", "sum is !ca");
  !f = op:++(4);
  !g = op:--(4);
  !cf = op:invokeMethod(!f, "getClass");
  op:log("info", "!f !g, ++ gives !cf");
  !h = op:round(2.6);
  !i = op:round(2.4);
  !ch = op:invokeMethod(!h, "getClass");
  op:log("info", "round !h !i gives !ch");
  !j = op:+(0.5, 0.25);
  op:log("info", "doubles !j");
}

() = comparisons() {
  if (op:lt(2, 10)) {
    op:log("info", "2 lt 10 numerically");
  }
  if (op:gt(10, 9.5)) {
    op:log("info", "10 gt 9.5");
  }
  if (op:==(2, 2.0)) {
    op:log("info", "2 == 2.0");
  }
  if (op:!=(2, 3)) {
    op:log("info", "2 != 3");
  }
  if (op:ge(3, 3) && op:le(3, 3) && op:geq(4, 3) && op:leq(3, 4)) {
    op:log("info", "ge le geq leq");
  }
  if (op:lt(apple, banana)) {
    op:log("info", "apple lt banana");
  }
  if (op:==(mug, mug) && ~op:==(mug, cup)) {
    op:log("info", "symbols equal");
  }
  if (op:==(mug, "mug")) {
    op:log("info", "symbol equals its text");
  }
  if (op:gt(3, 2) && ~op:gt(2, 3) && ~op:lt(3, 3) && ~op:ge(2, 3) && ~op:le(3, 2)) {
    op:log("info", "strict and non-strict");
  }
  if (op:equals("x", "x") && op:notEquals("x", "y")) {
    op:log("info", "equals notEquals");
  }
}

() = logic() {
  if (op:and(true, true, true)) {
    op:log("info", "and of three true");
  }
  if (op:and(true, true, false)) {
    op:log("info", "WRONG and of three");
  }
  if (op:and(true)) {
    op:log("info", "and of one");
  }
  if (op:||(false, true)) {
    op:log("info", "or op");
  }
  if (op:!(false)) {
    op:log("info", "not op");
  }
  !x = op:and(false, true);
  op:log("info", "and value !x");
}

() = randoms() {
  !sawLow = false;
  !sawHigh = false;
  for (!n = 0; !n lt 300; !n ++) {
    !r = op:randomInt(3, 5);
    if (op:lt(!r, 3) || op:ge(!r, 5)) {
      op:log("error", "randomInt out of range !r");
    }
    if (op:==(!r, 3)) {
      !sawLow = true;
    }
    if (op:==(!r, 4)) {
      !sawHigh = true;
    }
    !d = op:randomDouble(1, 2);
    if (op:lt(!d, 1) || op:ge(!d, 2)) {
      op:log("error", "randomDouble out of range !d");
    }
  }
  op:log("info", "saw 3 !sawLow saw 4 !sawHigh");
}

() = logLevels() {
  op:log("trace", "t");
  op:log("debug", "d");
  op:log("info", "i");
  op:log("warn", "w");
  op:log("error", "e");
  op:log("WARN", "upper");
  op:log("Info", "mixed");
}

() = badLogLevel() {
  op:log("info", "before");
  op:log("verbose", "never");
  op:log("info", "WRONG after");
}

() = badLogLevelCaught() {
  try {
    op:log("shout", "never");
  } catch(FAIL, !e) {
    op:log("info", "caught !e");
  }
}

() = javaCalls() {
  !sb = op:newObject("java.lang.StringBuilder", "ab");
  op:invokeMethod(!sb, "append", "cd");
  op:invokeMethod(!sb, "append", 5);
  op:invokeMethod(!sb, "append", true);
  op:invokeMethod(!sb, "insert", 0, "<");
  !s = op:invokeMethod(!sb, "toString");
  op:log("info", "built !s");
  !m = op:invokeStaticMethod("java.lang.Math", "max", 3, 9);
  !cm = op:invokeMethod(!m, "getClass");
  !md = op:invokeStaticMethod("java.lang.Math", "max", 3, 9.5);
  op:log("info", "max !m (!cm) and !md");
  !v = op:invokeStaticMethod("java.lang.String", "valueOf", 42);
  !len = op:invokeMethod(!v, "length");
  op:log("info", "valueOf !v length !len");
  !big = op:newObject("java.math.BigDecimal", "1.50");
  !scale = op:invokeMethod(!big, "scale");
  op:log("info", "bigdecimal !big scale !scale");
  !up = op:invokeMethod("robot", "toUpperCase");
  op:log("info", "upper !up");
}

() = javaCallFails() {
  op:invokeMethod("text", "noSuchMethod");
}

() = newObjectFails() {
  op:newObject("no.such.Clazz");
}

() = listOps() {
  !l = op:newArrayList("java.lang.String");
  op:add(!l, "a");
  op:add(!l, "b");
  op:add(!l, "c");
  op:add(!l, 1, "x");
  !n = op:size(!l);
  !g = op:get(!l, 1);
  op:log("info", "list !l size !n get1 !g");
  !old = op:set(!l, 0, "A");
  op:log("info", "set replaced !old: !l");
  !found = op:remove(!l, "b");
  op:log("info", "remove by value gave !found: !l");
  !notFound = op:remove(!l, "zzz");
  op:log("info", "remove missing gave !notFound");
  if (op:contains(!l, "c") && ~op:contains(!l, "b")) {
    op:log("info", "contains");
  }
  !more = op:newArrayList();
  op:add(!more, "d");
  op:addAll(!l, !more);
  !sub = op:subList(!l, 1, 3);
  op:log("info", "after addAll !l sub !sub");
  op:clear(!l);
  if (op:isEmpty(!l)) {
    op:log("info", "cleared");
  }
}

() = setOps() {
  !s = op:newHashSet("java.lang.String");
  !first = op:add(!s, "x");
  !again = op:add(!s, "x");
  op:log("info", "add !first then !again");
  if (op:contains(!s, "x")) {
    op:log("info", "set contains x");
  }
  !r = op:remove(!s, "x");
  !n = op:size(!s);
  op:log("info", "removed !r size !n");
}

() = mapOps() {
  !m = op:newHashMap("java.lang.String", "java.lang.Integer");
  !prev = op:put(!m, "k", 7);
  !prev2 = op:put(!m, "k", 8);
  if (op:isNull(!prev)) {
    op:log("info", "first put gave null, second !prev2");
  }
  !v = op:get(!m, "k");
  !missing = op:get(!m, "nope");
  if (op:isNull(!missing)) {
    op:log("info", "get !v, missing key gives null");
  }
  if (op:containsKey(!m, "k") && op:containsValue(!m, 8) && ~op:containsKey(!m, "nope")) {
    op:log("info", "contains key and value");
  }
  !keys = op:keySet(!m);
  !entries = op:entrySet(!m);
  op:log("info", "keys !keys entries !entries");
  !r = op:remove(!m, "k");
  !n = op:size(!m);
  op:log("info", "removed !r size !n");
}

() = stringOps() {
  if (op:startsWith("robot", "ro") && op:endsWith("robot", "ot") && op:equalsIgnoreCase("ROBOT", "robot")) {
    op:log("info", "string ops");
  }
  java.lang.String !unset;
  if (op:isNull(!unset)) {
    op:log("info", "isNull");
  }
}

() = unknownOperator() {
  op:log("info", "before");
  op:frobnicate(1, 2);
  op:log("info", "WRONG after");
}

() = noOverload() {
  op:size(42);
}

() = removeByIndex() {
  !l = op:newArrayList("java.lang.String");
  op:add(!l, "a");
  op:add(!l, "b");
  op:add(!l, "c");
  !removed = op:remove(!l, 0);
  op:log("info", "remove(list, 0) gave !removed: !l");
  !i = 1;
  !removed2 = op:remove(!l, !i);
  op:log("info", "remove(list, !i) gave !removed2: !l");
}
