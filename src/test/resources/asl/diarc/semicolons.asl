// A ';' missing right before a '}' is put in (a warning), as DIARC's parser does.
() = finallyRunsAfterExit() {
    try {
        exit(FAIL)
    } finally {
        op:log("info", "finally ran")
    }
}
