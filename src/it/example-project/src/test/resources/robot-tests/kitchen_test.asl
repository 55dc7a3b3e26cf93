// Test actions: each one is a JUnit test (KitchenScriptsTest), passing when it succeeds.

() = testTidyUpEmptiesTheTable["the mug and the plate end up in the gripper"]() {
    act:tidyUp();
    if (act:querySupport(on(table, X))) {
        exit(FAIL, notEmpty(table));
    }
}

() = testTheGlassSlips() {
    act:assertBelief(on(table, glass));
    try {
        act:fetch(glass);
    } catch (!why) {
        op:log("info", "as expected: !why");
        return;
    }
    exit(FAIL, not(slipped(glass)));
}
