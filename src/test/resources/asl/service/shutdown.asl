// A long action whose cleanup must run when the Goal Manager stops: a finally block and an
// onInterrupt cancel hook, each logging one line on stdout.

() = guarded(long ?ms) {
    onInterrupt : {
        cancel : act:cleanup();
    }
    try {
        op:sleep(?ms);
    } finally {
        op:log("info", "finally ran");
    }
}

() = cleanup() {
    op:log("info", "onInterrupt cancel ran");
}
