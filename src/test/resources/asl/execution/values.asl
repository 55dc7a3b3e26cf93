// Values: return values, defaults, arguments by value, strings, declared types, typed symbols.
import java.lang.String as Text;
import java.lang.Integer;

(int ?r) = square(int ?x) {
  ?r = op:*(?x, ?x);
}

(int ?q, int ?m) = divmod(int ?a, int ?b) {
  ?q = op:invokeStaticMethod("java.lang.Math", "floorDiv", ?a, ?b);
  ?m = op:invokeStaticMethod("java.lang.Math", "floorMod", ?a, ?b);
}

() = returnValues() {
  !s = act:square(7);
  op:log("info", "square !s");
  (!q, !m) = act:divmod(17, 5);
  op:log("info", "divmod !q !m");
  !first = act:divmod(9, 4);
  op:log("info", "first of two !first");
  !t = act:twice(21);
  op:log("info", "primitive !t");
}

(java.lang.String ?r = "fallback") = maybeReturn(java.lang.Boolean ?set) {
  if (?set) {
    ?r = "set";
  }
}

() = hello(java.lang.String ?a = "world", java.lang.String ?b = "!") {
  op:log("info", "hello ?a?b");
}

() = defaults() {
  act:hello();
  act:hello("Ada");
  act:hello("Ada", "?");
  !r1 = act:maybeReturn(false);
  !r2 = act:maybeReturn(true);
  op:log("info", "returns !r1 !r2");
}

() = modify(int ?v) {
  ?v = 99;
  !local = "callee";
  op:log("info", "callee sees ?v");
}

() = byValue() {
  !v = 5;
  !local = "caller";
  act:modify(!v);
  op:log("info", "caller keeps !v !local");
}

() = strings() {
  java.lang.String !name = "Jim";
  java.lang.String !unset;
  op:log("info", "Hello !name");
  op:log("info", "escaped \!name and \?actor");
  op:log("info", "actor ?actor");
  op:log("info", "unset !unset stays");
  op:log("info", "unknown !neverHeardOf stays");
  op:log("info", "glued !name!name, (!name)");
  op:log("info", "quote \" and backslash \\ kept");
  !obj = "mug";
  !p = on(!obj, table);
  op:log("info", "predicate !p");
}

(int ?out) = inc(int ?n) {
  ?out = op:++(?n);
  op:log("info", "inc ?n -> ?out");
}

() = conversions() {
  !a = act:inc("3");
  !b = act:inc(41);
  double !d = "2.5";
  !e = op:*(!d, 2);
  op:log("info", "double !d times two !e");
  int !n;
  !n = op:+(1, 2);
  op:log("info", "int local !n");
  java.lang.String !s = 12;
  !len = op:invokeMethod(!s, "length");
  op:log("info", "string local !s of length !len");
  java.lang.Boolean !flag = "true";
  if (!flag) {
    op:log("info", "boolean from text");
  }
}

() = badConversion() {
  act:inc("abc");
}

() = pick(Symbol ?obj:physobj) {
  op:log("info", "picked ?obj");
}

() = showType(Symbol ?s) {
  op:log("info", "symbol ?s");
}

() = typedSymbols() {
  act:pick(cup:physobj);
  act:showType(mug:physobj);
  act:showType(mug);
  !t = cup:physobj;
  op:log("info", "local !t");
}

() = aliases() {
  Text !str = "hello";
  Integer !n = 3;
  op:log("info", "alias !str !n");
}

() = declaredFromCall() {
  java.lang.String !s = op:newObject("java.lang.String", "xyz");
  int !sq = act:square(3);
  op:log("info", "declared !s !sq");
}

() = peek() {
  op:log("info", "callee sees !secret");
  !secret = "callee's own";
  op:log("info", "callee has !secret");
}

() = ownScope() {
  !secret = "caller's";
  act:peek();
  op:log("info", "caller has !secret");
}

() = suffixes() {
  !l = op:invokeMethod(1l, "getClass");
  !f = op:invokeMethod(0.5f, "getClass");
  !d = op:invokeMethod(2.0d, "getClass");
  !i = op:invokeMethod(7, "getClass");
  !x = op:invokeMethod(2.5, "getClass");
  op:log("info", "!l !f !d !i !x");
}

() = badLocalConversion() {
  int !n;
  !n = "not a number";
}

(int ?r) = early() {
  ?r = 5;
  exit(SUCCESS);
  ?r = 6;
}

(int ?r) = earlyReturn() {
  ?r = 7;
  return;
}

(int ?r) = failsAfterSetting() {
  ?r = 8;
  exit(FAIL);
}

() = earlyEnds() {
  !a = act:early();
  !b = act:earlyReturn();
  !c = 1;
  try {
    !c = act:failsAfterSetting();
  } catch() {
    op:log("info", "failed call leaves !c");
  }
  op:log("info", "early !a !b");
}
