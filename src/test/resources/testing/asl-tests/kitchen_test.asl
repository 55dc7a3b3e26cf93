// Test actions for testing/kitchen.asl, run by AslTestsTest: each test action is a JUnit test.

() = testFetchesTheMug["the mug ends up in the gripper"]() {
    act:fetch(mug);
    if (~act:querySupport(holding(?actor, mug))) {
        exit(FAIL, not(holding(?actor, mug)));
    }
}

// fails on purpose: the glass slips out of the gripper
() = testGlassSlips() {
    op:log("info", "trying the glass");
    act:fetch(glass);
}

() = test_plate_by_default(Symbol ?thing = plate) {
    act:fetch(?thing);
}

// an input without a default: reported as a failing test, not run
() = testNeedsAThing(Symbol ?thing) {
    act:fetch(?thing);
}

// fails on purpose: never ends (the kit's timeout ends it)
() = testWaitsForever() {
    act:wait();
}

// not a test action: "test" is followed by a lower-case letter
() = testify() {
    exit(FAIL);
}

() = helper() {
}
