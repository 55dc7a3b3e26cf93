// Goals whose primitives, operators or async blocks end in a VirtualMachineError (docs/goals.md,
// "When the JVM fails a goal").

() = overflowInPrimitive() {
  act:overflow();
}

() = overflowInline() {
  act:overflowInline();
}

() = outOfMemoryInPrimitive() {
  act:outOfMemory();
}

() = internalErrorInPrimitive() {
  act:internalError();
}

() = outOfMemoryInOperator() {
  op:invokeStaticMethod("io.goalmanager.testsupport.Faulty", "throwOutOfMemory");
}

() = catchDoesNotTakeIt() {
  try {
    act:outOfMemory();
  } catch (!e) {
    op:log("info", "WRONG caught !e");
  }
  op:log("info", "WRONG went on");
}

() = nested() {
  act:outOfMemoryInPrimitive();
  op:log("info", "WRONG went on");
}

() = locked() {
  locks : arm;
  act:outOfMemory();
}

() = lockedFine() {
  locks : arm;
  act:fine();
}

() = asyncFails() {
  async {
    op:sleep(50);
    act:outOfMemory();
  }
  while (true) {
    op:sleep(10);
  }
}

() = fine() {
  act:fine();
}

() = sleepy() {
  op:sleep(60000);
}
