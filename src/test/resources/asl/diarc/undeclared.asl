// Variables used without a declaration start unbound (each is a warning when the file loads).
() = countsWithoutDeclarations() {
    while (op:lt(?i, ?target)) {
        op:++(?i, ?i);
    }
    op:log("info", "never bound: ?i");
    if (false) {
        !head = seen;
    }
    !unbound = op:isNull(!head);
    op:log("info", "head is null: !unbound");
    act:takesOne(!nothing);
}

() = takesOne(Symbol ?x) {
    !r = op:isNull(?x);
    op:log("info", "got null: !r");
}
