package com.example.robot;

import io.goalmanager.testing.AslTests;
import io.goalmanager.testing.TestGoalManager;
import org.junit.jupiter.api.DynamicNode;
import org.junit.jupiter.api.TestFactory;

import java.util.stream.Stream;

class KitchenScriptsTest {
    // one JUnit test per test action of src/test/resources/robot-tests/*.asl
    @TestFactory
    Stream<DynamicNode> scriptTests() {
        return AslTests.fromResources("robot-tests", TestGoalManager.builder()
                .scriptResource("robot/kitchen.asl")
                .prologResource("robot/kitchen.pl")
                .component(() -> new Gripper("glass")));
    }
}
