// Actions the service tests run: quick ones, sleeping ones, a failing one, and one with effects.

() = quick() {
    !x = op:+(1, 2);
}

() = sleepy(long ?ms) {
    op:sleep(?ms);
}

() = goTo(Symbol ?to) {
    effects : {
        success : at(?actor,?to);
    }
    op:sleep(5);
}

() = broken() {
    exit(FAIL, broken(arm));
}
