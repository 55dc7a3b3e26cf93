// try / catch / finally, exit, return, fail conditions and how failures travel.

() = exactStatus() {
  try {
    exit(FAIL_PRECONDITIONS);
  } catch(FAIL_NOTFOUND) {
    op:log("info", "WRONG notfound");
  } catch(FAIL) {
    op:log("info", "WRONG plain fail");
  } catch(FAIL_PRECONDITIONS) {
    op:log("info", "caught preconditions");
  }
  op:log("info", "after try");
}

() = plainFailIsNotAnyFailure() {
  try {
    exit(FAIL_POSTCONDITIONS);
  } catch(FAIL) {
    op:log("info", "WRONG plain fail caught postconditions");
  }
}

() = catchAllEmpty() {
  try {
    exit(FAIL_OBLIGATIONS);
  } catch() {
    op:log("info", "caught by catch()");
  }
}

() = catchAllVariable() {
  try {
    exit(FAIL_CHILD, broken(arm));
  } catch(!e) {
    op:log("info", "caught !e");
  }
}

() = firstMatchWins() {
  try {
    exit(FAIL_NOTFOUND);
  } catch(FAIL_NOTFOUND) {
    op:log("info", "first");
  } catch(FAIL_NOTFOUND) {
    op:log("info", "WRONG second");
  } catch() {
    op:log("info", "WRONG catch-all");
  }
  try {
    exit(FAIL_NOTFOUND);
  } catch() {
    op:log("info", "catch-all first");
  } catch(FAIL_NOTFOUND) {
    op:log("info", "WRONG specific after catch-all");
  }
}

() = noMatchingCatch() {
  try {
    exit(FAIL_NOTFOUND, missing(thing));
  } catch(FAIL_PRECONDITIONS) {
    op:log("info", "WRONG catch");
  } finally {
    op:log("info", "finally on the way out");
  }
  op:log("info", "WRONG after try");
}

() = needsKitchen() {
  conditions : {
    pre : at(?actor, kitchen);
  }
  op:log("info", "WRONG body ran");
}

() = needsTwo() {
  conditions : {
    pre : at(?actor, kitchen);
    pre : awake(?actor);
    pre : lit(lamp);
  }
}

() = preconditionCondition() {
  try {
    act:needsKitchen();
  } catch(FAIL_PRECONDITIONS, !e) {
    op:log("info", "pre: !e");
  }
  try {
    act:needsTwo();
  } catch(FAIL_PRECONDITIONS, !e) {
    op:log("info", "two: !e");
  }
}

() = missingActionCondition() {
  try {
    act:noSuchThing(1);
  } catch(FAIL_NOTFOUND, !e) {
    op:log("info", "missing: !e");
  }
}

() = exceptionCondition() {
  try {
    act:explode("boom went off");
  } catch(FAIL, !e) {
    op:log("info", "exception: !e");
  }
}

() = uncaughtException() {
  act:explode("boom went off");
}

() = finallyOnSuccess() {
  try {
    op:log("info", "body");
  } catch() {
    op:log("info", "WRONG catch");
  } finally {
    op:log("info", "finally");
  }
  op:log("info", "after");
}

() = finallyOnCaughtFailure() {
  try {
    op:log("info", "body");
    exit(FAIL);
    op:log("info", "WRONG after exit");
  } catch() {
    op:log("info", "catch");
  } finally {
    op:log("info", "finally");
  }
  op:log("info", "after");
}

() = failureInCatchReplaces() {
  try {
    exit(FAIL_NOTFOUND);
  } catch() {
    op:log("info", "catch");
    exit(FAIL_POSTCONDITIONS, from(catchBlock));
  } finally {
    op:log("info", "finally");
  }
  op:log("info", "WRONG after");
}

() = failureInFinallyReplacesFailure() {
  try {
    exit(FAIL_NOTFOUND, from(tryBlock));
  } finally {
    exit(FAIL_OBLIGATIONS, from(finallyBlock));
  }
}

() = failureInFinallyReplacesSuccess() {
  try {
    op:log("info", "body ok");
  } catch() {
    op:log("info", "WRONG catch");
  } finally {
    exit(FAIL_CHILD, from(finallyBlock));
  }
  op:log("info", "WRONG after");
}

() = failureInFinallyAfterCatch() {
  try {
    exit(FAIL_NOTFOUND);
  } catch() {
    op:log("info", "catch");
  } finally {
    act:noSuchThing();
  }
}

() = exitSuccessInTry() {
  try {
    op:log("info", "before exit");
    exit(SUCCESS);
    op:log("info", "WRONG after exit");
  } catch() {
    op:log("info", "WRONG exit(SUCCESS) caught");
  } finally {
    op:log("info", "finally");
  }
  op:log("info", "WRONG after try");
}

() = returnInTry() {
  try {
    return;
  } catch() {
    op:log("info", "WRONG return caught");
  } finally {
    op:log("info", "finally after return");
  }
  op:log("info", "WRONG after try");
}

() = bareExit() {
  exit;
}

() = emptyExit() {
  exit();
}

() = exitWithCondition() {
  exit(FAIL_POSTCONDITIONS, not(door(open)));
}

// failures travel unchanged through several calls
() = level3() {
  op:log("info", "level3");
  exit(FAIL_OBLIGATIONS, deep(three));
}

() = level2() {
  try {
    act:level3();
  } catch(FAIL_NOTFOUND) {
    op:log("info", "WRONG level2 catch");
  } finally {
    op:log("info", "level2 finally");
  }
  op:log("info", "WRONG after level3");
}

() = level1() {
  act:level2();
  op:log("info", "WRONG after level2");
}

() = catchDeep() {
  try {
    act:level1();
  } catch(FAIL_PRECONDITIONS) {
    op:log("info", "WRONG pre");
  } catch(FAIL_OBLIGATIONS, !e) {
    op:log("info", "caught deep: !e");
  }
}

() = deepPrecondition3() {
  act:needsKitchen();
}

() = deepPrecondition2() {
  act:deepPrecondition3();
}

() = deepPrecondition() {
  act:deepPrecondition2();
}

() = innerExitSuccess() {
  op:log("info", "inner");
  exit(SUCCESS);
  op:log("info", "WRONG inner after exit");
}

() = exitEndsOnlyTheCurrentScript() {
  act:innerExitSuccess();
  op:log("info", "outer goes on");
}

() = nestedTry() {
  try {
    try {
      exit(FAIL_PRECONDITIONS);
    } catch(FAIL_NOTFOUND) {
      op:log("info", "WRONG inner catch");
    } finally {
      op:log("info", "inner finally");
    }
  } catch(FAIL_PRECONDITIONS) {
    op:log("info", "outer catch");
  } finally {
    op:log("info", "outer finally");
  }
}

() = rethrowFromCatch() {
  try {
    try {
      exit(FAIL_PRECONDITIONS, reason(first));
    } catch(!e) {
      op:log("info", "inner caught !e");
      exit(FAIL_NOTFOUND, reason(second));
    }
  } catch(FAIL_NOTFOUND, !e) {
    op:log("info", "outer caught !e");
  }
}

() = catchVariableNeedsNoDeclaration() {
  try {
    exit(FAIL, reason(one));
  } catch(FAIL, !why) {
    op:log("info", "why=!why");
  }
}

() = failingStepInsideTry() {
  try {
    op:log("info", "one");
    !empty = op:newArrayList();
    !x = op:get(!empty, 0);
    op:log("info", "WRONG two");
  } catch(!e) {
    op:log("info", "step failed");
  }
}

() = catchThenGoOn() {
  try {
    act:needsKitchen();
  } catch(FAIL_PRECONDITIONS) {
    op:log("info", "recovered");
  }
  op:log("info", "went on");
}
