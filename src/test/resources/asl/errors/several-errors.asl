// several semantic errors in one file: all are reported, in position order
() = first(Symbol ?x) {
    op:log("info", "?x");
    speed = 2;
}

() = second() {
    try { act:x(); } catch (FAIL, !e) { }
    exit(WRONG_STATUS);
}
() = third() {
    benfit = 1;
    java.lang.Integer !n;
    for (!i = 0; !j lt 3; !i++) { }
}
