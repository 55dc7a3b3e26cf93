// What the interpreter's fast paths must give exactly as the general paths do (InterpreterFastPathsTest).

// one op: site, called with other argument classes each round
() = pickSite() {
  !a = 1;
  !b = 2;
  for (!i = 0; !i lt 4; !i ++) {
    if (op:==(!i, 1)) {
      !a = 1.5;
      !b = "s";
    } elseif (op:==(!i, 2)) {
      !a = "p";
      !b = "q";
    } elseif (op:==(!i, 3)) {
      !a = 3;
      !b = 4;
    }
    !r = op:pick(!a, !b);
    op:log("info", "!i: !r");
  }
}

// an operator that keeps its argument array, called from a loop
() = keepSite() {
  for (!i = 0; !i lt 3; !i ++) {
    op:keep(!i, "x");
  }
}

// null arguments at a two-argument site, then values
() = nullsAtASite() {
  for (!i = 0; !i lt 3; !i ++) {
    if (op:==(!i, 2)) {
      !u = 1;
      !v = 1.0;
    }
    !same = op:==(!u, !v);
    op:log("info", "!i same !same");
  }
}

// stores into typed variables: exactly the declared class as it is, everything else converted
() = typedStores() {
  java.lang.Double !d = 2;
  int !n = 2.0;
  java.lang.String !s = 5;
  java.lang.Number !num = 7;
  !u = 3;
  op:log("info", "!d !n !s !num !u");
  !cd = op:invokeMethod(!d, "getClass");
  !cn = op:invokeMethod(!n, "getClass");
  !cnum = op:invokeMethod(!num, "getClass");
  !cu = op:invokeMethod(!u, "getClass");
  op:log("info", "!cd !cn !cnum !cu");
  !d = op:+(!d, 1);
  !n = op:+(!n, 1);
  op:log("info", "!d !n");
}

() = badTypedStore() {
  int !n = 1;
  !n = "not a number";
}

// loop comparisons on ints, on an int and a double, on symbols
() = forComparisons() {
  for (!i = 0; !i le 2; !i ++) {
    op:log("info", "le !i");
  }
  for (!i = 3; !i gt 1; !i --) {
    op:log("info", "gt !i");
  }
  for (!i = 0; !i lt 1.5; !i ++) {
    op:log("info", "lt-double !i");
  }
  for (!i = 2; !i ge 1.5; !i --) {
    op:log("info", "ge-double !i");
  }
}

// a failing step in a loop body fails the script as it does in a plain block
() = failInFor() {
  for (!i = 0; !i lt 3; !i ++) {
    op:log("info", "round !i");
    !x = op:randomInt(5, 1);
  }
}

() = failInWhile() {
  !i = 0;
  while (op:lt(!i, 3)) {
    op:log("info", "round !i");
    !x = op:randomInt(5, 1);
  }
}

() = failInBlock() {
  op:log("info", "round 0");
  !x = op:randomInt(5, 1);
}
