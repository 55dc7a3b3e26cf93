// Action status names in any case; a misspelt catch status takes every failure, as in DIARC.
() = failsItsPreconditions() {
    conditions : {
        pre : never(?actor);
    }
}

() = lowerCaseStatuses() {
    try {
        act:failsItsPreconditions();
    } catch (fail_preconditions, !e) {
        op:log("info", "caught !e");
    }
    exit(fail, lowered(?actor));
}

() = misspeltCatchTakesEveryFailure() {
    try {
        exit(FAIL_NOTFOUND);
    } catch (FAIL_PRECONDITONS) {
        op:log("info", "taken");
    }
}
