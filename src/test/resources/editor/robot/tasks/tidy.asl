// Household tasks built from navigation and manipulation.

() = tidyUp["put everything lying around back in its place"]() {
    java.util.List !things = op:newArrayList(java.lang.Object);
    op:add(!things, mug);
    op:add(!things, book);
    foreach (!t : !things) {
        try {
            act:fetch(!t, kitchen);
            act:putAway(!t);
        } catch (FAIL_PRECONDITIONS, !why) {
            op:log("warn", "cannot tidy !t: !why");
        }
    }
    goal:docked(?actor);
    op:log("info", "all tidy");
}
